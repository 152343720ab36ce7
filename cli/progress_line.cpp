#include "progress_line.hpp"

#include <unistd.h>

#include <cstdio>
#include <utility>

namespace terramech::cli {

ProgressLine::ProgressLine(std::string label, std::string what)
    : label_(std::move(label)),
      what_(std::move(what)),
      enabled_(isatty(STDERR_FILENO) != 0),
      start_(Clock::now()),
      last_(start_) {}

void ProgressLine::update(std::size_t done, std::size_t total) {
  if (!enabled_) return;
  const std::lock_guard lock(mutex_);
  draw(done, total);
}

void ProgressLine::tick() {
  if (!enabled_) return;
  const std::lock_guard lock(mutex_);
  ++ticks_;
  if ((ticks_ & 15) == 0) draw(ticks_, 0);
}

void ProgressLine::draw(std::size_t done, std::size_t total) {
  const auto now = Clock::now();
  if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(100)) {
    return;
  }
  last_ = now;
  drawn_ = true;
  const double seconds = std::chrono::duration<double>(now - start_).count();
  if (total == 0) {
    std::fprintf(stderr, "\r  %s: %zu %s, %.1f s", label_.c_str(), done, what_.c_str(), seconds);
  } else {
    constexpr int kWidth = 30;
    const double fraction = static_cast<double>(done) / static_cast<double>(total);
    std::string bar(static_cast<std::size_t>(fraction * kWidth), '#');
    bar.resize(kWidth, '.');
    std::fprintf(stderr, "\r  %s [%s] %3d%%  %zu of %zu %s, %.1f s", label_.c_str(), bar.c_str(),
                 static_cast<int>(100.0 * fraction), done, total, what_.c_str(), seconds);
  }
  std::fflush(stderr);
}

void ProgressLine::erase() {
  const std::lock_guard lock(mutex_);
  if (!drawn_) return;
  std::fputs("\r\x1b[K", stderr);
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace terramech::cli
