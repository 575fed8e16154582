#pragma once
// The live progress line of a long command on a terminal: one line on stderr, redrawn a few times a second
// with what runs now (reading a file, a pipeline stage, decimation's faces now → target with rate and
// estimated time left, enhancement's iteration i of N) and cleared when the command ends. Lines that stay
// (the per-stage lines) are printed through it so that they never mix with the live line. It writes to
// stderr only, so stdout, the output files and the JSON are what they are without it.

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "core/phases/progress.hpp"

namespace mesh567::app {

class ProgressDisplay {
 public:
  //! Draws the live line only when `live` (stderr is a terminal and the user did not ask for quiet).
  explicit ProgressDisplay(bool live);
  //! Clears the line and stops redrawing.
  ~ProgressDisplay();
  ProgressDisplay(const ProgressDisplay&) = delete;
  ProgressDisplay& operator=(const ProgressDisplay&) = delete;

  //! Whether standard error is a terminal.
  static bool stderr_is_terminal();

  //! A step without counts of its own ("reading bunny.off (45.2 MB)"): shown with the time it has taken.
  void begin(std::string label);
  //! A phase's report (RemeshOptions::on_progress); the counts replace the elapsed-time line.
  void update(const ProgressUpdate& update);
  //! Clears the line until the next begin or update (before other output on stderr).
  void idle();
  //! Prints `text` (ending in a newline) to stderr as a line that stays, above the live line.
  void print(const std::string& text);

 private:
  //! Formats and writes the live line; the caller holds mutex_.
  void draw_locked();
  void clear_locked();
  void redraw_until_stopped();

  using Clock = std::chrono::steady_clock;
  const bool live_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  bool shown_ = false;
  std::string label_;
  Clock::time_point started_ = Clock::now();
  std::optional<ProgressUpdate> latest_;
  //! The first report of the current phase: the rate is measured from it.
  std::optional<ProgressUpdate> first_;
  Clock::time_point first_at_;
  std::thread redrawer_;
};

}  // namespace mesh567::app
