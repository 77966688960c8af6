// A string of a results file that is not UTF-8 (one flipped byte of a job
// file path, say) is a damaged file, refused on read, rather than a
// summary --json that fails with exit 1 while it prints.
#include <catch2/catch.hpp>

#include "engine/io/results_error.hpp"
#include "engine/io/utf8_text.hpp"

using namespace isac::io;

TEST_CASE("UTF-8 text is told from bytes that are not", "[io][utf8]") {
  CHECK(is_utf8(""));
  CHECK(is_utf8("byte_flips.toml"));
  CHECK(is_utf8("\xC3\xA9t\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x93\xA1"));  // été € 📡
  CHECK_FALSE(is_utf8("byte_f\x93ips.toml"));                         // 'l' XOR 0xFF
  CHECK_FALSE(is_utf8("\xC3"));                                       // cut short
  CHECK_FALSE(is_utf8("\xC0\xAF"));                                   // overlong '/'
  CHECK_FALSE(is_utf8("\xED\xA0\x80"));                               // a surrogate
  CHECK_FALSE(is_utf8("\xF4\x90\x80\x80"));                           // past U+10FFFF
}

TEST_CASE("require_utf8 names the file and the string", "[io][utf8]") {
  REQUIRE(require_utf8("ok", "attribute 'seed'", "f.h5") == "ok");
  REQUIRE_THROWS_WITH(require_utf8("\xFF", "attribute 'job_file_path'", "f.h5"),
                      "f.h5: is damaged: attribute 'job_file_path' is not UTF-8 text");
}
