#include "check/isolation.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <new>
#include <random>

#include "check/format.h"
#include "check/result_json.h"
#include "check/step_checker.h"
#include "core/evaluate.h"

namespace dc::check {

// The one way besides a Theorem to a proved StepResult: in the parent, the verdict of the child
// that checked the step (the same binary, running the same core). See src/core/README.md.
class ChildVerdict {
 public:
  static void mark_proved(StepResult& r) { r.proved_in_child_ = true; }
};

namespace {

using Json = nlohmann::json;

// A proved verdict crosses the pipe only with this run's secret, drawn in the parent before the
// first fork (the child inherits it) and written only by serialize(), only for a result that
// is proved: a message written by anyone else cannot claim `proved`.
const std::string& run_secret() {
  static const std::string secret = [] {
    std::random_device rd;
    std::string s;
    for (int i = 0; i < 4; ++i) s += std::to_string(rd());
    return s;
  }();
  return secret;
}

// ---- the result as JSON: every field of StepResult, so that nothing is lost in the child ----

Json result_to_json(const StepResult& r) {
  Json j;
  j["verdict"] = int(r.verdict());
  if (r.verdict() == check::Verdict::proved) j["proved_by"] = run_secret();
  j["nonzero"] = r.nonzero;
  j["nonnegative"] = r.nonnegative;
  j["used"] = r.used;
  j["certificate"] = r.certificate;
  if (r.counterexample) j["counterexample"] = *r.counterexample;
  j["type"] = r.type;
  j["residual"] = r.residual;
  j["residual_value"] = r.residual_value;
  j["residual_form"] = r.residual_form ? serialize_form(*r.residual_form) : std::string();
  j["residual_shown"] = r.residual_shown;
  j["shown_conditions"] = Json::array();
  for (const auto& c : r.shown_conditions)
    j["shown_conditions"].push_back({serialize_form(*c.lhs), c.nonzero, to_text(c.rhs), c.text});
  j["message"] = r.message;
  j["hints"] = r.hints;
  j["instance"] = r.instance;
  j["instance_error"] = r.instance_error;
  j["witness"] = r.witness;
  j["no_admissible_point"] = r.no_admissible_point;
  j["discharged"] = r.discharged;
  j["contradiction"] = r.contradiction;
  j["cross_check"] = r.cross_check;
  j["seconds"] = r.seconds;
  return j;
}

StepResult step_from_json(const Json& j) {
  StepResult r;
  const auto verdict = check::Verdict(j.at("verdict").get<int>());
  if (const auto u = unproved_of(verdict)) {
    r.set_unproved(*u);
  } else if (j.contains("proved_by") && j["proved_by"] == run_secret()) {
    ChildVerdict::mark_proved(r);
  } else {
    throw std::runtime_error("a proved verdict not sent by this run's checking child");
  }
  r.nonzero = j.at("nonzero").get<std::vector<std::string>>();
  r.nonnegative = j.at("nonnegative").get<std::vector<std::string>>();
  r.used = j.at("used").get<std::vector<std::string>>();
  r.certificate = j.at("certificate").get<std::vector<std::vector<std::string>>>();
  if (j.contains("counterexample")) r.counterexample = j["counterexample"].get<Counterexample>();
  r.type = j.at("type").get<std::string>();
  r.residual = j.at("residual").get<std::vector<std::string>>();
  r.residual_value = j.at("residual_value").get<std::string>();
  r.residual_form = deserialize_form(j.at("residual_form").get<std::string>());
  r.residual_shown = j.at("residual_shown").get<std::string>();
  for (const auto& c : j.at("shown_conditions"))
    r.shown_conditions.push_back({deserialize_form(c[0].get<std::string>()), c[1].get<bool>(),
                                  GiNaC::numeric(c[2].get<std::string>().c_str()),
                                  c[3].get<std::string>()});
  r.message = j.at("message").get<std::string>();
  r.hints = j.at("hints").get<std::vector<std::string>>();
  r.instance = j.at("instance").get<std::string>();
  r.instance_error = j.at("instance_error").get<std::string>();
  r.witness = j.at("witness").get<std::vector<Assignment>>();
  r.no_admissible_point = j.at("no_admissible_point").get<bool>();
  r.discharged = j.at("discharged").get<std::vector<std::string>>();
  r.contradiction = j.at("contradiction").get<std::string>();
  r.cross_check = j.at("cross_check").get<CrossCheck>();
  r.seconds = j.at("seconds").get<double>();
  return r;
}

StepOutcome verdict_only(Unproved v, const std::string& message) {
  StepOutcome o;
  o.result.set_unproved(v);
  o.result.message = message;
  return o;
}

// ---- the child ----

// Resident memory of a process, from /proc (pages of 4 KiB, as statm counts them).
std::size_t resident_bytes(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/statm");
  std::size_t size = 0, resident = 0;
  in >> size >> resident;
  return resident * std::size_t(sysconf(_SC_PAGESIZE));
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

// A hard cap on the address space, twice the budget above what is mapped now, as a backstop to
// the parent's watch of resident memory (not under the sanitizers, which reserve terabytes of
// address space up front).
void cap_address_space(std::size_t budget) {
  if (kSanitized) return;
  std::ifstream in("/proc/self/statm");
  std::size_t pages = 0;
  in >> pages;
  const rlim_t cap = rlim_t(pages * std::size_t(sysconf(_SC_PAGESIZE)) + 2 * budget);
  const rlimit r{cap, cap};
  setrlimit(RLIMIT_AS, &r);
}

bool write_all(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += std::size_t(n);
  }
  return true;
}

// The child's messages: "B" and a job index when it begins a job, "R", a length and the
// outcome's JSON when it has finished it.
void send_begin(int fd, std::uint32_t k) {
  std::string m = "B";
  m.append(reinterpret_cast<const char*>(&k), sizeof k);
  write_all(fd, m);
}

bool send_result(int fd, const StepOutcome& o) {
  const std::string json = serialize(o);
  const std::uint64_t n = json.size();
  std::string m = "R";
  m.append(reinterpret_cast<const char*>(&n), sizeof n);
  return write_all(fd, m + json);
}

// Runs jobs[from...] one after another, reporting each.
[[noreturn]] void child(int fd, const std::vector<StepJob>& jobs, std::size_t from,
                        const StepBudget& budget) {
  cap_address_space(budget.memory_bytes);
  for (std::size_t k = from; k < jobs.size(); ++k) {
    send_begin(fd, std::uint32_t(k));
    if (!send_result(fd, run_guarded(jobs[k]))) _exit(3);
  }
  // _exit: no atexit handlers or static destructors of GiNaC and CLN in the child
  _exit(0);
}

// ---- the parent ----

struct Child {
  pid_t pid = -1;
  int fd = -1;
};

std::optional<Child> spawn(const std::vector<StepJob>& jobs, std::size_t from,
                           const StepBudget& budget) {
  run_secret();  // drawn before the fork: parent and child share it
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) return std::nullopt;
  std::fflush(nullptr);  // nothing buffered may be written twice, by parent and child
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]), close(fds[1]);
    return std::nullopt;
  }
  if (pid == 0) {
    close(fds[0]);
    child(fds[1], jobs, from, budget);
  }
  close(fds[1]);
  return Child{pid, fds[0]};
}

std::string gib(std::size_t bytes) {
  char s[32];
  if (bytes < (std::size_t(1) << 30))
    std::snprintf(s, sizeof s, "%.4g MiB", double(bytes) / double(1 << 20));
  else
    std::snprintf(s, sizeof s, "%.4g GiB", double(bytes) / double(std::size_t(1) << 30));
  return s;
}

std::string seconds_text(double s) {
  char t[32];
  std::snprintf(t, sizeof t, "%g s", s);
  return t;
}

// One child's run: reads its messages, watching the clock and the memory of the job it is on.
class Watch {
 public:
  Watch(const Child& c, const StepBudget& b, std::vector<std::optional<StepOutcome>>& out)
      : child_(c), budget_(b), out_(out) {}

  // Until the child closes its end, or a job overruns its budget (the child is then killed).
  void run() {
    char buf[65536];
    for (;;) {
      pollfd p{child_.fd, POLLIN, 0};
      if (poll(&p, 1, 20) > 0) {  // every 20 ms at the latest: the clock and the memory
        const ssize_t n = read(child_.fd, buf, sizeof buf);
        if (n > 0) {
          data_.append(buf, std::size_t(n));
          parse();
          continue;
        }
        if (n == 0 || (errno != EINTR && errno != EAGAIN)) return;
      }
      if (current_ && over_budget()) return;
    }
  }

  std::optional<std::size_t> current() const { return current_; }
  bool timed_out() const { return timed_out_; }
  bool over_memory() const { return over_memory_; }

 private:
  void parse() {
    for (;;) {
      if (data_.empty()) return;
      if (data_[0] == 'B') {
        std::uint32_t k = 0;
        if (data_.size() < 1 + sizeof k) return;
        std::memcpy(&k, data_.data() + 1, sizeof k);
        data_.erase(0, 1 + sizeof k);
        current_ = k;
        started_ = std::chrono::steady_clock::now();
        baseline_ = resident_bytes(child_.pid);
      } else {
        std::uint64_t n = 0;
        if (data_.size() < 1 + sizeof n) return;
        std::memcpy(&n, data_.data() + 1, sizeof n);
        if (data_.size() < 1 + sizeof n + n) return;
        const std::string json = data_.substr(1 + sizeof n, n);
        data_.erase(0, 1 + sizeof n + n);
        if (current_) out_[*current_] = outcome_of(json);
        current_.reset();
      }
    }
  }

  static StepOutcome outcome_of(const std::string& json) {
    try {
      return deserialize(json);
    } catch (const std::exception& e) {
      return verdict_only(Unproved::error,
                          std::string("internal error: unreadable step result: ") + e.what());
    }
  }

  bool over_budget() {
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    timed_out_ = s > budget_.seconds;
    const std::size_t rss = resident_bytes(child_.pid);
    over_memory_ = rss > baseline_ && rss - baseline_ > budget_.memory_bytes;
    return timed_out_ || over_memory_;
  }

  const Child& child_;
  const StepBudget& budget_;
  std::vector<std::optional<StepOutcome>>& out_;
  std::string data_;
  std::optional<std::size_t> current_;
  std::chrono::steady_clock::time_point started_;
  std::size_t baseline_ = 0;
  bool timed_out_ = false, over_memory_ = false;
};

// What became of the job a child was on when it stopped without finishing it.
StepOutcome unfinished(const Watch& w, int status, const rusage& usage, const StepBudget& budget) {
  if (w.timed_out())
    return verdict_only(Unproved::limit, "the step ran past its time budget of " +
                                             seconds_text(budget.seconds) + " (--step-timeout)");
  const std::size_t peak = std::size_t(usage.ru_maxrss) * 1024;
  if (w.over_memory() || (WIFSIGNALED(status) && peak >= budget.memory_bytes * 9 / 10))
    return verdict_only(Unproved::limit, "the step ran past its memory budget of " +
                                             gib(budget.memory_bytes) + " (--step-memory)");
  if (WIFSIGNALED(status))
    return verdict_only(Unproved::error,
                        "internal error: the check of this step died with signal " +
                            std::string(strsignal(WTERMSIG(status))));
  return verdict_only(Unproved::error,
                      "internal error: the check of this step stopped with exit status " +
                          std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1));
}

}  // namespace

std::string serialize(const StepOutcome& o) {
  Json j;
  j["result"] = result_to_json(o.result);
  j["input_error"] = o.input_error;
  j["code"] = int(o.code);
  j["message"] = o.message;
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

StepOutcome deserialize(const std::string& text) {
  const Json j = Json::parse(text);
  StepOutcome o;
  o.result = step_from_json(j.at("result"));
  o.input_error = j.at("input_error").get<bool>();
  o.code = diag::Code(j.at("code").get<int>());
  o.message = j.at("message").get<std::string>();
  return o;
}

StepOutcome run_guarded(const std::function<StepResult()>& check) {
  try {
    StepOutcome o;
    o.result = check();
    return o;
  } catch (const StepInputError& e) {
    StepOutcome o;
    o.input_error = true;
    o.code = e.code;
    o.message = e.what();
    return o;
  } catch (const core::LimitError& e) {
    return verdict_only(Unproved::limit, e.what());
  } catch (const std::bad_alloc&) {
    return verdict_only(Unproved::limit, "the step ran out of memory");
  } catch (const std::exception& e) {
    return verdict_only(Unproved::error,
                        std::string("internal error while checking the step: ") + e.what());
  } catch (...) {
    return verdict_only(Unproved::error,
                        "internal error while checking the step (unknown exception)");
  }
}

std::vector<StepOutcome> run_isolated(const std::vector<StepJob>& jobs, const StepBudget& budget) {
  std::vector<std::optional<StepOutcome>> out(jobs.size());
  std::size_t next = 0;
  while (next < jobs.size()) {
    const auto child = budget.isolate ? spawn(jobs, next, budget) : std::nullopt;
    if (!child) {  // in-process (asked for, or no process to be had): without budgets
      out[next] = run_guarded(jobs[next]);
      ++next;
      continue;
    }
    Watch watch(*child, budget, out);
    watch.run();
    if (watch.timed_out() || watch.over_memory()) kill(child->pid, SIGKILL);
    close(child->fd);
    int status = 0;
    rusage usage{};
    while (wait4(child->pid, &status, 0, &usage) < 0 && errno == EINTR) {
    }
    // the job it was on, if any, failed; the next child starts after it
    while (next < jobs.size() && out[next]) ++next;
    if (next < jobs.size()) {
      out[next] = unfinished(watch, status, usage, budget);
      ++next;
    }
  }
  std::vector<StepOutcome> done;
  for (auto& o : out) done.push_back(std::move(*o));
  return done;
}

}  // namespace dc::check
