#include "cli/large_stack.h"

#include <pthread.h>

namespace dc::cli {

namespace {

struct Job {
  const std::function<int()>* work;
  int result = 0;
};

void* run_job(void* arg) {
  auto* job = static_cast<Job*>(arg);
  job->result = (*job->work)();
  return nullptr;
}

}  // namespace

int run_with_stack(std::size_t bytes, const std::function<int()>& work) {
  pthread_attr_t attr;
  if (pthread_attr_init(&attr) != 0) return work();
  Job job{&work};
  pthread_t thread;
  // the stack is reserved address space; only the pages a deep input touches are used
  const bool started = pthread_attr_setstacksize(&attr, bytes) == 0 &&
                       pthread_create(&thread, &attr, run_job, &job) == 0;
  pthread_attr_destroy(&attr);
  if (!started) return work();
  pthread_join(thread, nullptr);
  return job.result;
}

}  // namespace dc::cli
