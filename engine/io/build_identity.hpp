#pragma once
// Which build of isac wrote a results file: recorded in every file
// (docs/results-format.md, "Provenance") so that shards of different builds
// are not merged by accident and a resume by another build is noticed.
#include <string>

namespace isac::io {

struct BuildIdentity {
  std::string version;   // `git describe --always --tags` of the source tree at build time
  bool dirty = false;    // the tree had uncommitted changes to tracked files
  std::string compiler;  // e.g. "GNU 12.2.0"
  std::string flags;     // C++ compile flags of the build type, warnings and OpenMP

  // version, "-dirty" when dirty, compiler and flags, in one line: equal keys
  // mean builds whose results may be mixed.
  std::string key() const;
  bool operator==(const BuildIdentity&) const = default;
};

// The build this program is (generated at build time into the build tree).
BuildIdentity this_build();

}  // namespace isac::io
