#include "engine/io/results_csv.hpp"

#include <cstdio>

#include "engine/io/results_layout.hpp"

namespace isac::io {

std::string csv_field(const std::string& text) {
  const bool quote = text.find_first_of(",\"\r\n") != std::string::npos ||
                     (!text.empty() && (text.front() == ' ' || text.back() == ' '));
  if (!quote) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string csv_number(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

namespace {

// Column order: the four result scalars, the status, then the violations.
constexpr std::size_t kBeforeStatus = 4;

std::string scalar_header() {
  std::string line;
  const auto& fields = layout::scalar_fields();
  for (std::size_t f = 0; f < fields.size(); ++f) {
    if (f == kBeforeStatus) line += ",status";
    line += std::string(",") + fields[f].name;
  }
  return line;
}

// One line per done job of `reader`: `lead` (ending in a comma, or empty),
// the job, algorithm and realization, `keys(point)` (each cell after a
// comma), then the scalars.
template <class KeyCells>
std::size_t write_rows(const ResultsReader& reader, const std::string& lead, KeyCells keys,
                       std::ostream& out) {
  const ResultsManifest& m = reader.manifest();
  const auto& fields = layout::scalar_fields();
  std::vector<std::vector<double>> scalars;
  for (const layout::ScalarField& f : fields) scalars.push_back(reader.scalar(f.name));
  const std::vector<algorithms::JobStatus> status = reader.status();
  const std::vector<std::uint8_t> done = reader.done();
  std::size_t rows = 0;
  for (std::size_t i = 0; i < m.job_count(); ++i) {
    if (done[i] == 0) continue;
    std::string line = lead + std::to_string(i) + "," +
                       csv_field(m.algorithms[static_cast<std::size_t>(m.job_algorithm[i])]) + "," +
                       std::to_string(m.job_realization[i]);
    line += keys(static_cast<std::size_t>(m.job_point[i]));
    for (std::size_t f = 0; f < fields.size(); ++f) {
      if (f == kBeforeStatus) line += std::string(",") + algorithms::to_string(status[i]);
      line.append(",").append(csv_number(scalars[f][i]));
    }
    out << line << '\n';
    ++rows;
  }
  return rows;
}

}  // namespace

std::size_t write_results_csv(const ResultsReader& reader, std::ostream& out) {
  const ResultsManifest& m = reader.manifest();
  std::string line = "job,algorithm,realization";
  for (const SweptColumn& c : m.swept) line.append(",").append(csv_field(c.key));
  out << line << scalar_header() << '\n';
  return write_rows(
      reader, "",
      [&](std::size_t point) {
        std::string cells;
        for (const SweptColumn& c : m.swept)
          cells.append(",").append(c.numeric ? csv_number(c.numbers[point])
                                             : csv_field(c.texts[point]));
        return cells;
      },
      out);
}

std::size_t write_stacked_csv(const std::vector<const ResultsReader*>& readers,
                              const KeyColumns& keys, std::ostream& out) {
  std::string line = "file,job,algorithm,realization";
  for (const std::string& k : keys.keys()) line.append(",").append(csv_field(k));
  out << line << scalar_header() << '\n';
  std::size_t rows = 0;
  for (std::size_t f = 0; f < readers.size(); ++f) {
    rows += write_rows(
        *readers[f], csv_field(readers[f]->path()) + ",",
        [&](std::size_t point) {
          std::string cells;
          for (std::size_t k = 0; k < keys.keys().size(); ++k)
            cells.append(",").append(csv_field(key_cell(keys.value(f, point, k), 17)));
          return cells;
        },
        out);
  }
  return rows;
}

}  // namespace isac::io
