#pragma once

#include <string>

namespace wsdf::daemon {

/// The live-view page (daemon/live_view/live_view.html, embedded at build time; the same file is
/// installed to share/wsdf-slam/live_view/index.html): one self-contained HTML file with its script.
std::string LiveViewPageHtml();

}  // namespace wsdf::daemon
