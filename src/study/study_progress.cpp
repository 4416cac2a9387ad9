#include "study/study_progress.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace finepack {

std::string format_duration(double seconds) {
  if (!(seconds >= 0.0)) return "?";
  if (seconds < 10.0) return fmt::format("{:.1f} s", seconds);
  if (seconds < 90.0) return fmt::format("{:.0f} s", seconds);
  const auto minutes = static_cast<long>(std::lround(seconds / 60.0));
  if (minutes < 60) return fmt::format("{} min", minutes);
  return fmt::format("{} h {:02d} min", minutes / 60, static_cast<int>(minutes % 60));
}

StudyProgress::StudyProgress(std::size_t total, std::size_t done, double pending_cost, int jobs,
                             bool quiet)
    : total_(total),
      done_(done),
      pending_cost_(pending_cost),
      jobs_(std::max(1, jobs)),
      quiet_(quiet),
      start_(Clock::now()) {}

std::string StudyProgress::eta() const {
  if (measured_cost_ <= 0.0) return "";
  const std::size_t left = total_ - done_ - failed_;
  if (left == 0) return "0 s";
  const double lanes =
      static_cast<double>(std::min<std::size_t>(left, static_cast<std::size_t>(jobs_)));
  return format_duration(pending_cost_ * (measured_wall_ / measured_cost_) / lanes);
}

void StudyProgress::opening(const std::string& study, const std::string& dir, std::size_t to_run,
                            int threads_per_case, int processes_per_case) const {
  if (quiet_) return;
  fmt::print(stderr, "study {}: {} case{} in {}: {} finished, {} to run", study, total_,
             total_ == 1 ? "" : "s", dir, done_, to_run);
  if (to_run == 0) {
    fmt::print(stderr, "\n");
    return;
  }
  const std::string threads = threads_per_case > 0 ? fmt::format("{} thread{}", threads_per_case,
                                                                 threads_per_case > 1 ? "s" : "")
                                                   : std::string("all cores");
  const std::string processes =
      processes_per_case > 1 ? fmt::format("{} processes x ", processes_per_case) : "";
  fmt::print(stderr,
             " ({} at a time, {}{} each); at most {:.3g} particle-steps (runs stop once at "
             "rest)\n",
             jobs_, processes, threads, pending_cost_);
}

void StudyProgress::closing(const std::string& study, std::size_t ran, std::size_t failed,
                            bool interrupted, const std::string& table) const {
  if (interrupted) {
    fmt::print(
        stderr,
        "\nstudy {}: interrupted with {} of {} cases finished; run the same command again to "
        "go on (an interrupted case continues from its checkpoint)\n",
        study, done_, total_);
    return;
  }
  if (quiet_ && failed == 0) return;
  fmt::print(stderr, "study {}: {} of {} cases finished ({} by this invocation){}; table in {}\n",
             study, done_, total_, ran,
             failed == 0 ? "" : fmt::format(", {} FAILED (run the study again to retry)", failed),
             table);
}

void StudyProgress::started(const std::string& name, std::size_t position) {
  std::lock_guard lock(mutex_);
  if (quiet_) return;
  const std::string left = eta();
  fmt::print(stderr, "study: case {} of {}: {} ({} finished{})\n", position + 1, total_, name,
             done_, left.empty() ? "" : ", about " + left + " left");
}

void StudyProgress::retire(double cost) { pending_cost_ = std::max(0.0, pending_cost_ - cost); }

void StudyProgress::finished(const std::string& name, double cost, double wall_s,
                             const nlohmann::json& s) {
  std::lock_guard lock(mutex_);
  retire(cost);
  ++done_;
  measured_cost_ += cost;
  measured_wall_ += wall_s;
  if (quiet_) return;
  auto number = [&](const char* key) {
    const auto it = s.find(key);
    return it != s.end() && it->is_number() ? fmt::format("{:.4f}", it->get<double>())
                                            : std::string("-");
  };
  const std::string left = eta();
  fmt::print(
      stderr,
      "study: [{}/{}] {} finished in {} (t = {:.4g} s{}): porosity {}, bulk {}, coordination {}{}; "
      "{} elapsed\n",
      done_, total_, name, format_duration(wall_s), s.value("simulated_time", 0.0),
      s.value("settled", false) ? ", settled" : "", number("porosity"), number("porosity_bulk"),
      number("coordination_number"),
      done_ + failed_ < total_ && !left.empty() ? ", about " + left + " left" : "",
      format_duration(std::chrono::duration<double>(Clock::now() - start_).count()));
}

void StudyProgress::failed(const std::string& name, double cost, const std::string& why) {
  std::lock_guard lock(mutex_);
  retire(cost);
  // The case stays unfinished: a later run of the study retries it.
  ++failed_;
  fmt::print(stderr, "study: case {} FAILED: {}\n", name, why);
}

}  // namespace finepack
