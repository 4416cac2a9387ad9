// What a running study tells the user: a line when a case starts and when it
// ends, with cases done and the estimated time left. The estimate scales the
// remaining cases' cost (particle-steps up to their end time, an upper bound
// since runs stop once at rest) by the wall time per cost unit measured on
// the cases this invocation has finished so far.
#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>

namespace finepack {

class StudyProgress {
 public:
  // total: cases in the study; done: already finished before this invocation;
  // pending_cost: summed cost of the cases to run; jobs: cases run at once.
  StudyProgress(std::size_t total, std::size_t done, double pending_cost, int jobs, bool quiet);

  // The first line: what is finished, what will run and how.
  void opening(const std::string& study, const std::string& dir, std::size_t to_run,
               int threads_per_case, int processes_per_case) const;
  void started(const std::string& name, std::size_t position);
  void finished(const std::string& name, double cost, double wall_s, const nlohmann::json& summary);
  void failed(const std::string& name, double cost, const std::string& why);
  // The last line (also with --quiet when something failed or stopped).
  void closing(const std::string& study, std::size_t ran, std::size_t failed, bool interrupted,
               const std::string& table) const;

  // "12 min" etc.; empty before this invocation has finished its first case.
  [[nodiscard]] std::string eta() const;
  [[nodiscard]] std::size_t done() const { return done_; }

 private:
  using Clock = std::chrono::steady_clock;
  void retire(double cost);  // a case left the queue (finished or failed)

  mutable std::mutex mutex_;
  std::size_t total_, done_, failed_ = 0;
  double pending_cost_;
  double measured_cost_ = 0.0, measured_wall_ = 0.0;
  int jobs_;
  bool quiet_;
  Clock::time_point start_;
};

// 42 s, 12 min, 1 h 05 min.
std::string format_duration(double seconds);

}  // namespace finepack
