// The bundled corpus (derivations/): every file checks without errors, every block meets its
// expectation, and every accepted block has a one-edit twin `<name>_twin` that is refuted, so
// the corpus shows the checker discriminates.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <map>

#include "check/check_file.h"
#include "support/corpus_files.h"

using dc::check::Verdict;

namespace {

using dc::test::corpus_files;

}  // namespace

TEST_CASE("every corpus file meets its expectations, with twins", "[corpus]") {
  const auto files = corpus_files();
  REQUIRE(files.size() >= 3);
  dc::check::CheckOptions options;
  for (const auto& path : files) {
    INFO(path);
    const auto r = dc::check::check_file(path, options);
    for (const auto& d : r.rendered_diagnostics) UNSCOPED_INFO(d);
    CHECK_FALSE(r.bad_input);
    CHECK(r.internal_errors.empty());
    std::map<std::string, const dc::check::BlockResult*> by_name;
    for (const auto& b : r.blocks) by_name[b.name] = &b;
    for (const auto& b : r.blocks) {
      INFO("block " << b.name);
      CHECK(b.met);
      if (b.expect == dc::syntax::Expectation::refuted) {
        bool exact = false;
        for (const auto& s : b.steps)
          if (s.verdict() == Verdict::refuted && s.counterexample && s.counterexample->exact)
            exact = true;
        CHECK(exact);  // twins are refuted at exact points
        continue;
      }
      const auto twin = by_name.find(b.name + "_twin");
      INFO("an accepted block needs a twin named " << b.name << "_twin that must be refuted");
      REQUIRE(twin != by_name.end());
      CHECK(twin->second->expect == dc::syntax::Expectation::refuted);
    }
  }
}
