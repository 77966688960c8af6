#include "engine/io/bounded_input.hpp"

#include <stdexcept>
#include <vector>

#include "engine/io/results_size.hpp"

namespace isac::io {

std::string read_at_most(std::istream& in, std::size_t limit, const std::string& where,
                         const std::string& command) {
  std::string text;
  std::vector<char> block(1 << 16);
  while (in) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    text.append(block.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > limit) {
      throw std::invalid_argument(where + ": larger than " + format_bytes(limit) + ", the most " +
                                  command + " reads");
    }
  }
  return text;
}

}  // namespace isac::io
