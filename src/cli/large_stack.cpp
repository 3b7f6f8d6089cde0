#include "cli/large_stack.h"

#include <pthread.h>

namespace dc::cli {

namespace {

struct Job {
  const std::function<int()>* body;
  int result = 70;
};

void* run(void* arg) {
  auto* job = static_cast<Job*>(arg);
  job->result = (*job->body)();
  return nullptr;
}

}  // namespace

int run_on_large_stack(const std::function<int()>& body, std::size_t bytes) {
  Job job{&body};
  pthread_attr_t attr;
  pthread_t thread;
  // without a thread (no memory for its stack), run here: a deep input may then overflow
  if (pthread_attr_init(&attr) != 0) return body();
  const bool ok = pthread_attr_setstacksize(&attr, bytes) == 0 && pthread_create(&thread, &attr, run, &job) == 0;
  pthread_attr_destroy(&attr);
  if (!ok) return body();
  pthread_join(thread, nullptr);
  return job.result;
}

}  // namespace dc::cli
