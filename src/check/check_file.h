#pragma once
// The checker's driver: a file's text in, its result tree out. Parse and type errors become
// diagnostics; every step of every well-typed block is checked, independently, so one run
// reports every wrong line.
#include <string>

#include "check/options.h"
#include "check/result.h"

namespace dc::check {

FileResult check_source(std::string path, std::string text, const CheckOptions& options);

/// Reads the file (a read error becomes an E501 diagnostic) and checks it.
FileResult check_file(const std::string& path, const CheckOptions& options);

}  // namespace dc::check
