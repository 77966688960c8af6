#include "engine/io/utf8_text.hpp"

#include "engine/io/results_error.hpp"

namespace isac::io {

bool is_utf8(std::string_view text) {
  for (std::size_t at = 0; at < text.size();) {
    const auto lead = static_cast<unsigned char>(text[at]);
    std::size_t length = 0;
    unsigned low = 0x80, high = 0xBF;  // the second byte's range (RFC 3629 table)
    if (lead < 0x80) {
      ++at;
      continue;
    } else if (lead >= 0xC2 && lead <= 0xDF) {
      length = 2;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
      length = 3;
      if (lead == 0xE0) low = 0xA0;
      if (lead == 0xED) high = 0x9F;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
      length = 4;
      if (lead == 0xF0) low = 0x90;
      if (lead == 0xF4) high = 0x8F;
    } else {
      return false;
    }
    if (at + length > text.size()) return false;
    for (std::size_t k = 1; k < length; ++k) {
      const auto byte = static_cast<unsigned char>(text[at + k]);
      if (byte < (k == 1 ? low : 0x80) || byte > (k == 1 ? high : 0xBF)) return false;
    }
    at += length;
  }
  return true;
}

const std::string& require_utf8(const std::string& text, const std::string& what,
                                const std::string& file) {
  if (!is_utf8(text)) throw ResultsFileError(file, "is damaged: " + what + " is not UTF-8 text");
  return text;
}

}  // namespace isac::io
