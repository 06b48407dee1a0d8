#include "tools/offline/progress_bar.h"

#include <unistd.h>

#include <string>

namespace wsdf {

ProgressBar::ProgressBar(std::FILE* stream, std::size_t total)
    : stream_(stream), total_(total), enabled_(total > 0 && ::isatty(::fileno(stream)) == 1) {}

ProgressBar::~ProgressBar() {
  if (enabled_ && last_percent_ >= 0) std::fputs("\n", stream_);
}

void ProgressBar::Update(std::size_t done) {
  if (!enabled_) return;
  const int percent = static_cast<int>(done * 100 / total_);
  if (percent == last_percent_) return;
  last_percent_ = percent;
  constexpr int kWidth = 40;
  const int filled = percent * kWidth / 100;
  std::fprintf(stream_, "\r[%s%s] %3d%% %zu/%zu", std::string(static_cast<std::size_t>(filled), '#').c_str(),
               std::string(static_cast<std::size_t>(kWidth - filled), ' ').c_str(), percent, done, total_);
  std::fflush(stream_);
}

}  // namespace wsdf
