#include "solvers/conic/sdpa_format.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

#include <unistd.h>

#include "solvers/conic/psd_vector.hpp"

namespace isac::conic {

namespace {

class LineReader {
 public:
  LineReader(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}

  // The next line that is not blank or a comment; false at end of file.
  bool next(std::string& line) {
    while (std::getline(in_, line)) {
      ++number_;
      for (char& ch : line)
        if (ch == ',' || ch == '(' || ch == ')' || ch == '{' || ch == '}' || ch == '\r') ch = ' ';
      const auto first = line.find_first_not_of(" \t");
      if (first == std::string::npos) continue;
      if (line[first] == '"' || line[first] == '*') continue;
      return true;
    }
    return false;
  }

  [[noreturn]] void fail(const std::string& reason) const {
    throw SdpaError(name_ + ":" + std::to_string(number_) + ": " + reason);
  }

 private:
  std::istream& in_;
  std::string name_;
  int number_ = 0;
};

bool parse_double(const std::string& token, double& value) {
  std::string text = token;
  for (char& ch : text)
    if (ch == 'D' || ch == 'd') ch = 'e';
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' && std::isfinite(value);
}

bool parse_int(const std::string& token, long& value) {
  char* end = nullptr;
  value = std::strtol(token.c_str(), &end, 10);
  return end != token.c_str() && *end == '\0';
}

// Split at whitespace as `stream >> token` does in the classic locale, but
// without a stream per line: constructing one (its locale) cost more than
// the rest of reading a small file such as truss1.
std::vector<std::string> tokens(const std::string& line) {
  std::vector<std::string> out;
  const auto space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  for (std::size_t i = 0; i < line.size();) {
    while (i < line.size() && space(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !space(line[i])) ++i;
    if (i > start) out.emplace_back(line, start, i - start);
  }
  return out;
}

// A header line (m, the number of blocks, the block sizes): integer tokens,
// optionally followed by a comment such as SDPLIB's "=mDIM". A comment starts
// at the first token that does not begin like a number; a number-like token
// that is not an integer is an error, so that nothing is silently dropped.
std::vector<long> header_ints(const std::string& line, const LineReader& reader) {
  std::vector<long> out;
  for (const std::string& token : tokens(line)) {
    if (token.find_first_of("0123456789+-.") != 0) break;
    long v = 0;
    if (!parse_int(token, v)) reader.fail("expected an integer, found '" + token + "'");
    out.push_back(v);
  }
  return out;
}

// The integers of a header line that must hold exactly `count` of them.
std::vector<long> header_line(const std::string& line, std::size_t count, const std::string& what,
                              const LineReader& reader) {
  const std::vector<long> values = header_ints(line, reader);
  if (values.size() != count) {
    reader.fail("expected " + what + " on one line (" + std::to_string(count) +
                (count == 1 ? " integer" : " integers") + "), found " +
                std::to_string(values.size()));
  }
  return values;
}

// The solver indexes rows with int; it keeps about 80 vectors of all rows
// (with the default settings, 60 of them the Anderson acceleration's history
// of 30) and a few n x n work matrices for the largest PSD block. Block
// sizes that overflow the index or cannot fit in this machine's memory are
// refused here, before anything of that size is allocated.
void check_problem_size(const SdpaProblem& p, const LineReader& reader) {
  std::int64_t rows = 0;
  std::int64_t largest = 0;
  for (const int size : p.blocks) {
    const std::int64_t n = std::abs(static_cast<std::int64_t>(size));
    rows += size < 0 ? n : n * (n + 1) / 2;
    if (size > 0) largest = std::max(largest, n);
  }
  if (rows > std::numeric_limits<int>::max() / 2) {
    reader.fail("the blocks need " + std::to_string(rows) +
                " rows, more than the solver's index range (" +
                std::to_string(std::numeric_limits<int>::max() / 2) + ")");
  }
  const double bytes =
      8.0 * (80.0 * static_cast<double>(rows) +
             6.0 * static_cast<double>(largest) * static_cast<double>(largest) + 8.0 * p.m);
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page_size = sysconf(_SC_PAGESIZE);
  const double memory = pages > 0 && page_size > 0 ? double(pages) * double(page_size) : 0.0;
  if (memory > 0.0 && bytes > memory) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "the blocks need about %.3g GB of memory to solve; this machine has %.3g GB",
                  bytes / 1e9, memory / 1e9);
    reader.fail(text);
  }
}

}  // namespace

SdpaProblem parse_sdpa(std::istream& in, const std::string& name) {
  LineReader reader(in, name);
  std::string line;
  SdpaProblem p;
  if (!reader.next(line)) reader.fail("missing the number of constraint matrices m");
  const long m = header_line(line, 1, "the number of constraint matrices m", reader)[0];
  if (m < 1 || m > 10000000) reader.fail("expected the number of constraint matrices m >= 1");
  p.m = static_cast<int>(m);

  if (!reader.next(line)) reader.fail("missing the number of blocks");
  const long nb = header_line(line, 1, "the number of blocks", reader)[0];
  if (nb < 1 || nb > 10000000) reader.fail("expected the number of blocks >= 1");
  const int nblocks = static_cast<int>(nb);

  if (!reader.next(line)) reader.fail("missing block sizes");
  for (const long size :
       header_line(line, static_cast<std::size_t>(nblocks), "the block sizes", reader)) {
    if (size == 0 || std::abs(size) > 100000) reader.fail("block size must be a nonzero integer");
    p.blocks.push_back(static_cast<int>(size));
  }
  check_problem_size(p, reader);

  if (!reader.next(line)) reader.fail("missing the objective vector c");
  const auto words = tokens(line);
  if (words.size() != static_cast<std::size_t>(p.m)) {
    reader.fail("expected the objective vector c on one line (" + std::to_string(p.m) +
                " numbers), found " + std::to_string(words.size()) + " tokens");
  }
  p.c.resize(p.m);
  for (int i = 0; i < p.m; ++i) {
    if (!parse_double(words[i], p.c[i]))
      reader.fail("bad number '" + words[i] + "' in the objective vector c");
  }

  std::map<std::tuple<int, int, int, int>, std::size_t> seen;
  while (reader.next(line)) {
    const auto words = tokens(line);
    if (words.size() != 5)
      reader.fail("expected 'matrix block row col value' (5 tokens), found " +
                  std::to_string(words.size()));
    long matrix = 0, block = 0, row = 0, col = 0;
    double value = 0.0;
    if (!parse_int(words[0], matrix) || !parse_int(words[1], block) || !parse_int(words[2], row) ||
        !parse_int(words[3], col))
      reader.fail("expected integers for 'matrix block row col'");
    if (!parse_double(words[4], value)) reader.fail("bad value '" + words[4] + "'");
    if (matrix < 0 || matrix > p.m)
      reader.fail("matrix number " + std::to_string(matrix) + " outside 0.." + std::to_string(p.m));
    if (block < 1 || block > nblocks)
      reader.fail("block number " + std::to_string(block) + " outside 1.." +
                  std::to_string(nblocks));
    const int size = std::abs(p.blocks[block - 1]);
    if (row < 1 || row > size || col < 1 || col > size)
      reader.fail("index (" + std::to_string(row) + ", " + std::to_string(col) +
                  ") outside block " + std::to_string(block) + " of size " + std::to_string(size));
    if (p.blocks[block - 1] < 0 && row != col)
      reader.fail("off-diagonal entry in diagonal block " + std::to_string(block));
    SdpaEntry e{static_cast<int>(matrix), static_cast<int>(block - 1),
                static_cast<int>(std::min(row, col) - 1), static_cast<int>(std::max(row, col) - 1),
                value};
    const auto key = std::make_tuple(e.matrix, e.block, e.row, e.col);
    const auto found = seen.find(key);
    if (found != seen.end()) reader.fail("duplicate entry for the same matrix position");
    seen.emplace(key, p.entries.size());
    p.entries.push_back(e);
  }
  return p;
}

SdpaProblem read_sdpa(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw SdpaError(path + ":0: is a directory");
  std::ifstream in(path);
  if (!in) throw SdpaError(path + ":0: cannot open file");
  return parse_sdpa(in, path);
}

void write_sdpa(const SdpaProblem& p, std::ostream& out) {
  out << "\"written by isac::conic\n";
  out << p.m << "\n" << p.blocks.size() << "\n";
  for (std::size_t i = 0; i < p.blocks.size(); ++i) out << (i ? " " : "") << p.blocks[i];
  out << "\n";
  out << std::setprecision(17);
  for (int i = 0; i < p.m; ++i) out << (i ? " " : "") << p.c[i];
  out << "\n";
  for (const SdpaEntry& e : p.entries)
    out << e.matrix << " " << e.block + 1 << " " << e.row + 1 << " " << e.col + 1 << " " << e.value
        << "\n";
}

void write_sdpa(const SdpaProblem& p, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw SdpaError(path + ": cannot be opened for writing");
  write_sdpa(p, out);
  out.close();
  if (!out) throw SdpaError(path + ": could not be written completely");
}

std::vector<bool> hermitian_blocks(const SdpaProblem& sdpa) {
  const int nblocks = static_cast<int>(sdpa.blocks.size());
  std::vector<bool> ok(nblocks, false);
  for (int k = 0; k < nblocks; ++k) ok[k] = sdpa.blocks[k] > 0 && sdpa.blocks[k] % 2 == 0;
  // The candidate blocks' entries (upper triangle, duplicates summed as
  // to_conic sums them), sorted so that each (block, matrix) is one run, in
  // which entries are found by binary search.
  struct Entry {
    int block, matrix, row, col;
    double value;
    auto key() const { return std::tie(block, matrix, row, col); }
  };
  std::vector<Entry> entries;
  for (const SdpaEntry& e : sdpa.entries)
    if (ok[e.block])
      entries.push_back(
          {e.block, e.matrix, std::min(e.row, e.col), std::max(e.row, e.col), e.value});
  std::sort(entries.begin(), entries.end(),
            [](const Entry& a, const Entry& b) { return a.key() < b.key(); });
  std::size_t merged = 0;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (merged > 0 && entries[merged - 1].key() == entries[i].key())
      entries[merged - 1].value += entries[i].value;
    else
      entries[merged++] = entries[i];
  }
  entries.resize(merged);
  // Entries computed as sums of complex products carry rounding of about one
  // unit in the last place of the largest entry; the structure is accepted
  // up to 1e-12 of that.
  for (std::size_t first = 0; first < entries.size();) {
    const int block = entries[first].block, matrix = entries[first].matrix;
    std::size_t last = first;
    double magnitude = 0.0;  // largest |entry| of this (block, matrix)
    for (; last < entries.size() && entries[last].block == block && entries[last].matrix == matrix;
         ++last)
      magnitude = std::max(magnitude, std::abs(entries[last].value));
    const int n = sdpa.blocks[block] / 2;
    auto same = [&](double a, double b) { return std::abs(a - b) <= 1e-12 * magnitude; };
    // The value at (row, col) of this (block, matrix), searched in its run.
    auto get = [&](int row, int col) {
      if (row > col) std::swap(row, col);
      const auto end = entries.begin() + static_cast<std::ptrdiff_t>(last);
      const auto it = std::lower_bound(
          entries.begin() + static_cast<std::ptrdiff_t>(first), end, std::make_pair(row, col),
          [](const Entry& a, const std::pair<int, int>& b) {
            return std::tie(a.row, a.col) < std::tie(b.first, b.second);
          });
      return it != end && it->row == row && it->col == col ? it->value : 0.0;
    };
    for (std::size_t i = first; i < last && ok[block]; ++i) {
      const int row = entries[i].row, col = entries[i].col;
      const double v = entries[i].value;
      if (row < n && col < n) {
        ok[block] = same(get(row + n, col + n), v);
      } else if (row >= n && col >= n) {
        ok[block] = same(get(row - n, col - n), v);
      } else {  // upper-right quarter: (p, n + q) holds -B(p, q), B antisymmetric
        const int p = row, q = col - n;
        ok[block] = same(p != q ? get(q, n + p) : 0.0, p != q ? -v : v);
      }
    }
    first = last;
  }
  return ok;
}

namespace {

// Where to_conic puts each block: its first row, and the cone.
struct ConicLayout {
  std::vector<bool> hermitian;
  std::vector<int> offset;
  int rows = 0;
  ConeSpec cone;
};

ConicLayout conic_layout(const SdpaProblem& sdpa, bool detect_hermitian) {
  ConicLayout layout;
  layout.hermitian =
      detect_hermitian ? hermitian_blocks(sdpa) : std::vector<bool>(sdpa.blocks.size(), false);
  layout.offset.resize(sdpa.blocks.size());
  int& rows = layout.rows;
  for (std::size_t k = 0; k < sdpa.blocks.size(); ++k)
    if (sdpa.blocks[k] < 0) {
      layout.offset[k] = rows;
      rows += -sdpa.blocks[k];
    }
  layout.cone.nonneg = rows;
  for (std::size_t k = 0; k < sdpa.blocks.size(); ++k)
    if (sdpa.blocks[k] > 0 && !layout.hermitian[k]) {
      layout.offset[k] = rows;
      rows += static_cast<int>(psd_rows(sdpa.blocks[k]));  // bounded by check_problem_size
      layout.cone.psd.push_back(sdpa.blocks[k]);
    }
  for (std::size_t k = 0; k < sdpa.blocks.size(); ++k)
    if (layout.hermitian[k]) {
      const int n = sdpa.blocks[k] / 2;
      layout.offset[k] = rows;
      rows += n * n;
      layout.cone.hpsd.push_back(n);
    }
  return layout;
}

}  // namespace

ConicProblem to_conic(const SdpaProblem& sdpa, bool detect_hermitian) {
  ConicProblem prob;
  const ConicLayout layout = conic_layout(sdpa, detect_hermitian);
  const std::vector<bool>& hermitian = layout.hermitian;
  const std::vector<int>& offset = layout.offset;
  const int rows = layout.rows;
  prob.cone = layout.cone;
  prob.b = Eigen::VectorXd::Zero(rows);
  prob.c = sdpa.c;
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(sdpa.entries.size());
  auto add = [&](int matrix, int row, double v) {
    if (matrix == 0)
      prob.b[row] -= v;
    else
      triplets.emplace_back(row, matrix - 1, -v);
  };
  for (const SdpaEntry& e : sdpa.entries) {
    const int size = sdpa.blocks[e.block];
    if (size < 0) {
      add(e.matrix, offset[e.block] + e.row, e.value);
    } else if (!hermitian[e.block]) {
      add(e.matrix, offset[e.block] + svec_index(size, e.col, e.row),
          e.row == e.col ? e.value : kSqrt2 * e.value);
    } else {
      // Hermitian row layout: column j holds (j, j), then (Re, Im) of (i, j), i > j.
      const int n = size / 2;
      auto start = [&](int j) { return offset[e.block] + j * (2 * n - j); };
      auto base = [&](int i, int j) { return start(j) + 2 * (i - j) - 1; };
      if (e.row < n && e.col < n) {
        const int i = e.col, j = e.row;  // lower-triangle position of A
        add(e.matrix, i == j ? start(j) : base(i, j), i == j ? e.value : kSqrt2 * e.value);
      } else if (e.row < n && e.col >= n) {
        const int p = e.row, q = e.col - n;
        if (p > q) add(e.matrix, base(p, q) + 1, -kSqrt2 * e.value);  // Im H(p, q) = B(p, q)
      }
    }
  }
  prob.a.resize(rows, sdpa.m);
  prob.a.setFromTriplets(triplets.begin(), triplets.end());
  prob.a.makeCompressed();
  return prob;
}

std::vector<Eigen::MatrixXd> sdpa_dual(const SdpaProblem& sdpa, const Eigen::VectorXd& y,
                                       bool detect_hermitian) {
  const ConicLayout layout = conic_layout(sdpa, detect_hermitian);
  if (y.size() != layout.rows)
    throw std::invalid_argument("sdpa_dual: y has " + std::to_string(y.size()) +
                                " rows, the cone program " + std::to_string(layout.rows));
  std::vector<Eigen::MatrixXd> blocks;
  blocks.reserve(sdpa.blocks.size());
  for (std::size_t k = 0; k < sdpa.blocks.size(); ++k) {
    const int size = sdpa.blocks[k];
    const int first = layout.offset[k];
    if (size < 0) {
      blocks.emplace_back(y.segment(first, -size));
    } else if (!layout.hermitian[k]) {
      Eigen::MatrixXd block(size, size);
      svec_to_matrix(y.segment(first, psd_rows(size)), size, block);
      blocks.push_back(std::move(block));
    } else {
      // tr(emb(H) emb(G)) = 2 Re tr(HG) for the real embedding emb(A + iB) =
      // [[A, -B], [B, A]], so half the embedding of the Hermitian dual has
      // the Hermitian block's inner products with every F_i.
      const int n = size / 2;
      Eigen::MatrixXcd h(n, n);
      vector_to_hermitian(y.segment(first, n * n), n, h);
      Eigen::MatrixXd block(size, size);
      block << h.real(), -h.imag(), h.imag(), h.real();
      blocks.push_back(0.5 * block);
    }
  }
  return blocks;
}

std::vector<Eigen::MatrixXd> sdpa_slack(const SdpaProblem& sdpa, const Eigen::VectorXd& x) {
  if (x.size() != sdpa.m)
    throw std::invalid_argument("sdpa_slack: x has " + std::to_string(x.size()) +
                                " entries, the problem " + std::to_string(sdpa.m) + " matrices");
  std::vector<Eigen::MatrixXd> blocks;
  blocks.reserve(sdpa.blocks.size());
  for (const int size : sdpa.blocks)
    blocks.push_back(size < 0 ? Eigen::MatrixXd::Zero(-size, 1)
                              : Eigen::MatrixXd::Zero(size, size));
  for (const SdpaEntry& e : sdpa.entries) {
    const double v = e.matrix == 0 ? -e.value : x[e.matrix - 1] * e.value;
    Eigen::MatrixXd& block = blocks[e.block];
    if (sdpa.blocks[e.block] < 0) {
      block(e.row, 0) += v;
    } else {
      block(e.row, e.col) += v;
      if (e.row != e.col) block(e.col, e.row) += v;
    }
  }
  return blocks;
}

SdpaProblem to_sdpa(const ConicProblem& prob) {
  if (prob.cone.zero != 0 || !prob.cone.soc.empty() || !prob.cone.hpsd.empty())
    throw std::invalid_argument("to_sdpa: only nonnegative and real PSD cones have an SDPA form");
  SdpaProblem sdpa;
  sdpa.m = prob.variables();
  sdpa.c = prob.c;
  if (prob.cone.nonneg > 0) sdpa.blocks.push_back(-prob.cone.nonneg);
  for (int n : prob.cone.psd) sdpa.blocks.push_back(n);
  // Row -> (block, i, j) of the SDPA layout.
  struct Place {
    int block, i, j;
  };
  std::vector<Place> places;
  places.reserve(prob.constraints());
  int block = 0;
  if (prob.cone.nonneg > 0) {
    for (int i = 0; i < prob.cone.nonneg; ++i) places.push_back({0, i, i});
    block = 1;
  }
  for (int n : prob.cone.psd) {
    for (int j = 0; j < n; ++j)
      for (int i = j; i < n; ++i) places.push_back({block, j, i});
    ++block;
  }
  auto weight = [&](const Place& p) { return p.i == p.j ? 1.0 : 1.0 / kSqrt2; };
  for (int r = 0; r < prob.constraints(); ++r)
    if (prob.b[r] != 0.0)
      sdpa.entries.push_back(
          {0, places[r].block, places[r].i, places[r].j, -prob.b[r] * weight(places[r])});
  for (int j = 0; j < prob.a.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(prob.a, j); it; ++it)
      if (it.value() != 0.0) {
        const Place& p = places[it.row()];
        sdpa.entries.push_back({j + 1, p.block, p.i, p.j, -it.value() * weight(p)});
      }
  return sdpa;
}

}  // namespace isac::conic
