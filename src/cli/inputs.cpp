#include "cli/inputs.h"

#include <algorithm>
#include <filesystem>

namespace dc::cli {

namespace {

namespace fs = std::filesystem;

bool is_real_directory(const fs::directory_entry& e) {
  std::error_code ec;
  return e.is_directory(ec) && !e.is_symlink(ec);
}

/// Appends the *.deriv entries below `dir`, and every subdirectory that cannot be listed.
void walk(const fs::path& dir, std::vector<Input>& out) {
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  for (; !ec && it != fs::directory_iterator(); it.increment(ec)) {
    if (is_real_directory(*it))
      walk(it->path(), out);
    else if (it->path().extension() == ".deriv")
      out.push_back({it->path().generic_string(), ""});
  }
  // also when listing fails halfway (it.increment): what was found is kept, the rest reported
  if (ec) out.push_back({dir.generic_string(), ec.message()});
}

}  // namespace

std::string not_a_derivation(const std::string& path) {
  struct Kind {
    std::string_view extension, what;
  };
  static constexpr Kind kinds[] = {{".tex", "a LaTeX file"},
                                   {".ltx", "a LaTeX file"},
                                   {".sty", "a LaTeX package"},
                                   {".cls", "a LaTeX class"},
                                   {".bib", "a BibTeX file"},
                                   {".md", "a Markdown file"},
                                   {".markdown", "a Markdown file"},
                                   {".pdf", "a PDF file"},
                                   {".png", "an image"},
                                   {".jpg", "an image"},
                                   {".jpeg", "an image"},
                                   {".svg", "an image"}};
  const std::string ext = fs::path(path).extension().string();
  for (const auto& k : kinds)
    if (ext == k.extension)
      return "not a derivation file: this is " + std::string(k.what) +
             "; derivcheck check reads .deriv files (the language of docs/language.md); derivcheck "
             "tex checks "
             "the equations of a LaTeX source in place (docs/tex.md)";
  return "";
}

std::vector<Input> collect_inputs(const std::vector<std::string>& args) {
  std::vector<Input> out;
  for (const auto& a : args) {
    std::error_code ec;
    if (!fs::is_directory(a, ec)) {
      out.push_back({a, ""});
      continue;
    }
    std::vector<Input> found;
    walk(a, found);
    std::sort(found.begin(), found.end(),
              [](const Input& x, const Input& y) { return x.path < y.path; });
    out.insert(out.end(), found.begin(), found.end());
  }
  return out;
}

}  // namespace dc::cli
