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

#include "check/step_checker.h"
#include "core/evaluate.h"

namespace dc::check {

namespace {

using Json = nlohmann::json;

// ---- the result as JSON: every field of StepResult, so that nothing is lost in the child ----

Json to_json(const std::vector<Assignment>& v) {
  Json j = Json::array();
  for (const auto& a : v) j.push_back({a.name, a.value});
  return j;
}

std::vector<Assignment> assignments(const Json& j) {
  std::vector<Assignment> v;
  for (const auto& a : j) v.push_back({a[0].get<std::string>(), a[1].get<std::string>()});
  return v;
}

Json to_json(const StepResult& r) {
  Json j;
  j["verdict"] = int(r.verdict);
  j["nonzero"] = r.nonzero;
  j["nonnegative"] = r.nonnegative;
  j["used"] = r.used;
  j["certificate"] = r.certificate;
  if (r.counterexample) {
    const auto& c = *r.counterexample;
    j["counterexample"] = {{"point", to_json(c.point)}, {"lhs", c.lhs},           {"rhs", c.rhs},
                           {"lhs_value", c.lhs_value},  {"rhs_value", c.rhs_value}, {"exact", c.exact}};
  }
  j["type"] = r.type;
  j["residual"] = r.residual;
  j["residual_value"] = r.residual_value;
  j["message"] = r.message;
  j["hints"] = r.hints;
  j["witness"] = to_json(r.witness);
  j["no_admissible_point"] = r.no_admissible_point;
  j["discharged"] = r.discharged;
  j["contradiction"] = r.contradiction;
  j["cross_check"] = {{"points", r.cross_check.points},
                      {"max_difference", r.cross_check.max_difference},
                      {"agrees", r.cross_check.agrees}};
  j["seconds"] = r.seconds;
  return j;
}

StepResult step_from_json(const Json& j) {
  StepResult r;
  r.verdict = core::Verdict(j.at("verdict").get<int>());
  r.nonzero = j.at("nonzero").get<std::vector<std::string>>();
  r.nonnegative = j.at("nonnegative").get<std::vector<std::string>>();
  r.used = j.at("used").get<std::vector<std::string>>();
  r.certificate = j.at("certificate").get<std::vector<std::vector<std::string>>>();
  if (j.contains("counterexample")) {
    const Json& c = j["counterexample"];
    r.counterexample = Counterexample{assignments(c.at("point")),
                                      c.at("lhs").get<std::vector<std::string>>(),
                                      c.at("rhs").get<std::vector<std::string>>(),
                                      c.at("lhs_value").get<std::string>(),
                                      c.at("rhs_value").get<std::string>(),
                                      c.at("exact").get<bool>()};
  }
  r.type = j.at("type").get<std::string>();
  r.residual = j.at("residual").get<std::vector<std::string>>();
  r.residual_value = j.at("residual_value").get<std::string>();
  r.message = j.at("message").get<std::string>();
  r.hints = j.at("hints").get<std::vector<std::string>>();
  r.witness = assignments(j.at("witness"));
  r.no_admissible_point = j.at("no_admissible_point").get<bool>();
  r.discharged = j.at("discharged").get<std::vector<std::string>>();
  r.contradiction = j.at("contradiction").get<std::string>();
  const Json& x = j.at("cross_check");
  r.cross_check.points = x.at("points").get<unsigned>();
  r.cross_check.max_difference = x.at("max_difference").get<double>();
  r.cross_check.agrees = x.at("agrees").get<bool>();
  r.seconds = j.at("seconds").get<double>();
  return r;
}

StepOutcome verdict_only(core::Verdict v, const std::string& message) {
  StepOutcome o;
  o.result.verdict = v;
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

[[noreturn]] void child(int fd, const std::function<StepResult()>& check, const StepBudget& budget) {
  cap_address_space(budget.memory_bytes);
  const std::string out = serialize(run_guarded(check));
  // _exit: no atexit handlers or static destructors of GiNaC and CLN in the child
  _exit(write_all(fd, out) ? 0 : 3);
}

// ---- the parent ----

struct Waited {
  bool timed_out = false, over_memory = false;
  std::string data;
};

// Reads the child's answer until it closes the pipe, watching the clock and its memory.
Waited collect(int fd, pid_t pid, const StepBudget& budget) {
  Waited w;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(budget.seconds);
  char buf[65536];
  for (;;) {
    pollfd p{fd, POLLIN, 0};
    const int ready = poll(&p, 1, 20);  // every 20 ms: the clock and the memory
    if (ready > 0) {
      const ssize_t n = read(fd, buf, sizeof buf);
      if (n > 0) {
        w.data.append(buf, std::size_t(n));
        continue;
      }
      if (n == 0) return w;  // the child closed the pipe: it is done
      if (errno != EINTR && errno != EAGAIN) return w;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      w.timed_out = true;
      return w;
    }
    if (resident_bytes(pid) > budget.memory_bytes) {
      w.over_memory = true;
      return w;
    }
  }
}

std::string gib(std::size_t bytes) {
  char s[32];
  std::snprintf(s, sizeof s, "%.3g GiB", double(bytes) / double(std::size_t(1) << 30));
  return s;
}

std::string seconds_text(double s) {
  char t[32];
  std::snprintf(t, sizeof t, "%g s", s);
  return t;
}

}  // namespace

std::string serialize(const StepOutcome& o) {
  Json j;
  j["result"] = to_json(o.result);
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
    return verdict_only(core::Verdict::limit, e.what());
  } catch (const std::bad_alloc&) {
    return verdict_only(core::Verdict::limit, "the step ran out of memory");
  } catch (const std::exception& e) {
    return verdict_only(core::Verdict::error, std::string("internal error while checking the step: ") + e.what());
  } catch (...) {
    return verdict_only(core::Verdict::error, "internal error while checking the step (unknown exception)");
  }
}

StepOutcome run_isolated(const std::function<StepResult()>& check, const StepBudget& budget) {
  if (!budget.isolate) return run_guarded(check);
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) return run_guarded(check);
  std::fflush(nullptr);  // nothing buffered may be written twice, by parent and child
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]), close(fds[1]);
    return run_guarded(check);
  }
  if (pid == 0) {
    close(fds[0]);
    child(fds[1], check, budget);
  }
  close(fds[1]);
  const Waited w = collect(fds[0], pid, budget);
  close(fds[0]);
  if (w.timed_out || w.over_memory) kill(pid, SIGKILL);
  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  if (w.timed_out)
    return verdict_only(core::Verdict::limit, "the step ran past its time budget of " + seconds_text(budget.seconds) +
                                                  " (--step-timeout)");
  const std::size_t peak = std::size_t(usage.ru_maxrss) * 1024;
  if (w.over_memory || (WIFSIGNALED(status) && peak >= budget.memory_bytes * 9 / 10))
    return verdict_only(core::Verdict::limit, "the step ran past its memory budget of " + gib(budget.memory_bytes) +
                                                  " (--step-memory)");
  if (WIFSIGNALED(status))
    return verdict_only(core::Verdict::error, "internal error: the check of this step died with signal " +
                                                  std::string(strsignal(WTERMSIG(status))));
  try {
    return deserialize(w.data);
  } catch (const std::exception& e) {
    // an address-space cap hit inside GMP or FLINT aborts without a word: the memory budget
    if (WIFEXITED(status) && WEXITSTATUS(status) != 0 && w.data.empty())
      return verdict_only(core::Verdict::error, "internal error: the check of this step exited with status " +
                                                    std::to_string(WEXITSTATUS(status)));
    return verdict_only(core::Verdict::error, std::string("internal error: unreadable step result: ") + e.what());
  }
}

}  // namespace dc::check
