#pragma once

#include <memory>

#include <spdlog/logger.h>

namespace wsdf::runtime {

/// True when stderr is connected to the journal (systemd sets $JOURNAL_STREAM for StandardError=journal).
bool StderrIsJournal();

/// The daemon's logger on stderr. For the journal (`journald`): each line starts with its syslog priority
/// as `<N>` (sd-daemon(3): 7 debug, 6 info, 4 warning, 3 error, 2 critical), no colours, no timestamp of
/// our own (journald stamps lines). Otherwise: a coloured console with local timestamps.
std::shared_ptr<spdlog::logger> MakeDaemonLogger(bool journald);

}  // namespace wsdf::runtime
