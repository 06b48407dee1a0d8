#include "daemon/runtime/daemon_logging.h"

#include <cstdlib>
#include <string>

#include <spdlog/pattern_formatter.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/sinks/stdout_sinks.h>

namespace wsdf::runtime {
namespace {

/// `%*` in a pattern: the syslog priority of the message's level.
class SyslogPriorityFlag : public spdlog::custom_flag_formatter {
 public:
  void format(const spdlog::details::log_msg& msg, const std::tm&, spdlog::memory_buf_t& dest) override {
    char digit = '6';
    switch (msg.level) {
      case spdlog::level::trace:
      case spdlog::level::debug:
        digit = '7';
        break;
      case spdlog::level::info:
        digit = '6';
        break;
      case spdlog::level::warn:
        digit = '4';
        break;
      case spdlog::level::err:
        digit = '3';
        break;
      case spdlog::level::critical:
        digit = '2';
        break;
      default:
        break;
    }
    dest.push_back(digit);
  }
  std::unique_ptr<custom_flag_formatter> clone() const override {
    return spdlog::details::make_unique<SyslogPriorityFlag>();
  }
};

}  // namespace

bool StderrIsJournal() { return std::getenv("JOURNAL_STREAM") != nullptr; }

std::shared_ptr<spdlog::logger> MakeDaemonLogger(bool journald) {
  if (journald) {
    auto sink = std::make_shared<spdlog::sinks::stderr_sink_mt>();
    auto formatter = std::make_unique<spdlog::pattern_formatter>();
    formatter->add_flag<SyslogPriorityFlag>('*').set_pattern("<%*>%v");
    sink->set_formatter(std::move(formatter));
    auto logger = std::make_shared<spdlog::logger>("wsdf-slamd", sink);
    logger->flush_on(spdlog::level::trace);
    return logger;
  }
  auto sink = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  sink->set_pattern("%Y-%m-%d %H:%M:%S.%e %^%l%$ %v");
  auto logger = std::make_shared<spdlog::logger>("wsdf-slamd", sink);
  logger->flush_on(spdlog::level::info);
  return logger;
}

}  // namespace wsdf::runtime
