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

std::size_t write_results_csv(const ResultsReader& reader, std::ostream& out) {
  const ResultsManifest& m = reader.manifest();
  const auto& scalar_fields = layout::scalar_fields();

  // Column order: the four result scalars, the status, then the violations.
  constexpr std::size_t kBeforeStatus = 4;
  std::vector<std::vector<double>> scalars;
  for (const layout::ScalarField& f : scalar_fields) scalars.push_back(reader.scalar(f.name));
  const std::vector<algorithms::JobStatus> status = reader.status();
  const std::vector<std::uint8_t> done = reader.done();

  std::string line = "job,algorithm,realization";
  for (const SweptColumn& c : m.swept) line.append(",").append(csv_field(c.key));
  for (std::size_t f = 0; f < scalar_fields.size(); ++f) {
    if (f == kBeforeStatus) line += ",status";
    line += std::string(",") + scalar_fields[f].name;
  }
  out << line << '\n';

  std::size_t rows = 0;
  for (std::size_t i = 0; i < m.job_count(); ++i) {
    if (done[i] == 0) continue;
    const auto point = static_cast<std::size_t>(m.job_point[i]);
    line = std::to_string(i) + "," +
           csv_field(m.algorithms[static_cast<std::size_t>(m.job_algorithm[i])]) + "," +
           std::to_string(m.job_realization[i]);
    for (const SweptColumn& c : m.swept) {
      line.append(",").append(c.numeric ? csv_number(c.numbers[point]) : csv_field(c.texts[point]));
    }
    for (std::size_t f = 0; f < scalar_fields.size(); ++f) {
      if (f == kBeforeStatus) line += std::string(",") + algorithms::to_string(status[i]);
      line.append(",").append(csv_number(scalars[f][i]));
    }
    out << line << '\n';
    ++rows;
  }
  return rows;
}

}  // namespace isac::io
