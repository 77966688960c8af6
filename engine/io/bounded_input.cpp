#include "engine/io/bounded_input.hpp"

#include <algorithm>
#include <stdexcept>

#include "engine/io/results_size.hpp"

namespace isac::io {

std::string read_at_most(std::istream& in, std::size_t limit, const std::string& where,
                         const std::string& command) {
  std::string text;
  // Read straight into the text, in blocks doubling from 4 KiB to 64 KiB: a
  // small input (most SDPA and JSON files) touches one fresh page, not 16,
  // and each page first touched costs a fault, which is a sizeable part of
  // the whole run of `isac sdp` on a small problem (docs/experiments-log.md,
  // "Start-up").
  std::size_t block = std::size_t{1} << 12;
  while (in) {
    const std::size_t room = limit - text.size();  // text.size() <= limit here
    const std::size_t want = room < block ? room + 1 : block;
    const std::size_t old = text.size();
    text.resize(old + want);
    in.read(text.data() + old, static_cast<std::streamsize>(want));
    text.resize(old + static_cast<std::size_t>(in.gcount()));
    if (text.size() > limit) {
      throw std::invalid_argument(where + ": larger than " + format_bytes(limit) + ", the most " +
                                  command + " reads");
    }
    block = std::min(2 * block, std::size_t{1} << 16);
  }
  return text;
}

}  // namespace isac::io
