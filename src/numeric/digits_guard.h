#pragma once
// GiNaC::Digits is process-wide state: every evalf and every float made from a rational uses
// it. Raising it for one evaluation must not leak into the next (the exact core never reads
// it, but printers and other numeric checks do), even when the evaluation throws.
#include <ginac/ginac.h>

namespace dc::numeric {

class DigitsGuard {
 public:
  explicit DigitsGuard(long digits) : saved_(GiNaC::Digits) { GiNaC::Digits = digits; }
  ~DigitsGuard() { GiNaC::Digits = saved_; }
  DigitsGuard(const DigitsGuard&) = delete;
  DigitsGuard& operator=(const DigitsGuard&) = delete;

 private:
  long saved_;
};

}  // namespace dc::numeric
