#include "app/progress_display.hpp"

#include <unistd.h>

#include <cstdio>
#include <utility>

namespace mesh567::app {
namespace {

// Four redraws a second: smooth enough to watch, cheap enough for any terminal.
constexpr std::chrono::milliseconds kRedrawInterval{250};

std::string seconds_text(double seconds) {
  char text[32];
  if (seconds < 60.0) {
    std::snprintf(text, sizeof text, "%.1f s", seconds);
  } else {
    const auto whole = static_cast<long>(seconds);
    std::snprintf(text, sizeof text, "%ld:%02ld min", whole / 60, whole % 60);
  }
  return text;
}

std::string count_text(double count) {
  char text[32];
  if (count >= 1e6) {
    std::snprintf(text, sizeof text, "%.2fM", count / 1e6);
  } else if (count >= 1e4) {
    std::snprintf(text, sizeof text, "%.1fk", count / 1e3);
  } else {
    std::snprintf(text, sizeof text, "%.0f", count);
  }
  return text;
}

}  // namespace

ProgressDisplay::ProgressDisplay(bool live) : live_(live) {
  if (live_) redrawer_ = std::thread([this] { redraw_until_stopped(); });
}

ProgressDisplay::~ProgressDisplay() {
  if (!live_) return;
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
    clear_locked();
  }
  wake_.notify_all();
  redrawer_.join();
}

bool ProgressDisplay::stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

void ProgressDisplay::begin(std::string label) {
  if (!live_) return;
  const std::lock_guard lock(mutex_);
  label_ = std::move(label);
  started_ = Clock::now();
  latest_.reset();
  first_.reset();
  draw_locked();
}

void ProgressDisplay::update(const ProgressUpdate& update) {
  if (!live_) return;
  const std::lock_guard lock(mutex_);
  const bool new_phase = !first_ || first_->stage != update.stage;
  latest_ = update;
  if (new_phase) {
    first_ = update;
    first_at_ = Clock::now();
    draw_locked();
  }
}

void ProgressDisplay::idle() {
  if (!live_) return;
  const std::lock_guard lock(mutex_);
  label_.clear();
  latest_.reset();
  clear_locked();
}

void ProgressDisplay::print(const std::string& text) {
  const std::lock_guard lock(mutex_);
  clear_locked();
  std::fputs(text.c_str(), stderr);
  std::fflush(stderr);
}

void ProgressDisplay::draw_locked() {
  const Clock::time_point now = Clock::now();
  std::string line;
  if (latest_ && latest_->stage == Stage::decimate) {
    const ProgressUpdate& u = *latest_;
    const std::size_t target = u.faces - (u.total - u.done);
    line = "decimate   " + count_text(static_cast<double>(u.faces)) + " → " + count_text(static_cast<double>(target)) +
           " faces";
    const double seconds = std::chrono::duration<double>(now - first_at_).count();
    const double removed = static_cast<double>(u.done - first_->done);
    if (seconds > 0.2 && removed > 0.0) {
      const double rate = removed / seconds;
      line += "   " + count_text(rate) + " faces/s   about " +
              seconds_text(static_cast<double>(u.total - u.done) / rate) + " left";
    }
  } else if (latest_ && latest_->stage == Stage::enhance) {
    const std::size_t iteration = latest_->done < latest_->total ? latest_->done + 1 : latest_->total;
    line = "enhance    iteration " + std::to_string(iteration) + " of " + std::to_string(latest_->total) + "   " +
           seconds_text(std::chrono::duration<double>(now - started_).count());
  } else {
    line = label_ + "   " + seconds_text(std::chrono::duration<double>(now - started_).count());
  }
  // Carriage return, the line, "erase to the end of the line" for what a longer line left behind, and back
  // to the line's start: a note written to stderr meanwhile (by the input loader) overwrites the line
  // rather than running on after it.
  std::fprintf(stderr, "\r%s\x1b[K\r", line.c_str());
  std::fflush(stderr);
  shown_ = true;
}

void ProgressDisplay::clear_locked() {
  if (!shown_) return;
  std::fputs("\r\x1b[K", stderr);
  std::fflush(stderr);
  shown_ = false;
}

void ProgressDisplay::redraw_until_stopped() {
  std::unique_lock lock(mutex_);
  while (!wake_.wait_for(lock, kRedrawInterval, [this] { return stopping_; })) {
    if (!label_.empty() || latest_) draw_locked();
  }
}

}  // namespace mesh567::app
