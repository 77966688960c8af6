#include "engine/io/results_summary.hpp"

#include <cstdio>
#include <map>

#include "engine/io/precision_rule.hpp"
#include "engine/io/results_layout.hpp"
#include "engine/io/results_stack.hpp"

namespace isac::io {

namespace {

std::string format_number(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

std::string swept_text(const SweptColumn& column, std::size_t point) {
  return column.numeric ? format_number(column.numbers[point], 6) : column.texts[point];
}

nlohmann::json swept_json(const SweptColumn& column, std::size_t point) {
  if (column.numeric) return column.numbers[point];
  // TOML arrays of numbers and quoted strings are also valid JSON.
  nlohmann::json parsed = nlohmann::json::parse(column.texts[point], nullptr, false);
  return parsed.is_discarded() ? nlohmann::json(column.texts[point]) : parsed;
}

std::string interval_text(const MeanInterval& m) {
  if (!m.has_mean()) return "-";
  std::string text = format_number(m.mean, 6);
  if (m.has_interval()) text += " ± " + format_number(m.half_width, 3);
  return text;
}

nlohmann::json interval_json(const MeanInterval& m) {
  nlohmann::json j;
  j["mean"] = m.has_mean() ? nlohmann::json(m.mean) : nlohmann::json(nullptr);
  if (m.has_interval()) {
    j["ci95_half_width"] = m.half_width;
    j["ci95_low"] = m.mean - m.half_width;
    j["ci95_high"] = m.mean + m.half_width;
  } else {
    j["ci95_half_width"] = nullptr;
    j["ci95_low"] = nullptr;
    j["ci95_high"] = nullptr;
  }
  return j;
}

// Display width in terminal columns: counts UTF-8 code points (for "±").
std::size_t display_width(const std::string& s) {
  std::size_t w = 0;
  for (unsigned char c : s) w += (c & 0xC0) != 0x80;
  return w;
}

constexpr const char* kMeansOver = "means with 95% Student-t intervals over realizations";

std::string header_line(const ResultsSummary& summary, const std::string& path) {
  return path + ": " + std::to_string(summary.done) + " of " + std::to_string(summary.jobs) +
         " jobs done";
}

std::string status_words(const ResultsSummary& summary) {
  if (!summary.status) return "";
  return std::string(" of the ") + algorithms::to_string(*summary.status) + " jobs only";
}

std::vector<std::string> statistics_header(std::vector<std::string> keys, bool precision) {
  for (const char* h :
       {"algorithm", "n", "sum_rate (bit/Hz)", "crb_satisfaction", "energy_per_uav (J)", "not_ok"})
    keys.emplace_back(h);
  if (precision) keys.emplace_back("target");
  return keys;
}

void append_statistics(std::vector<std::string>& line, const SummaryRow& r,
                       const ResultsManifest& m) {
  line.push_back(m.algorithms[static_cast<std::size_t>(r.algorithm)]);
  // "3/5" while a sweep is unfinished, "5" when every realization is done;
  // a precision-driven point runs as many as its target needs.
  std::string count = std::to_string(r.n);
  if (r.n < r.jobs && !m.precision.active()) count.append("/").append(std::to_string(r.jobs));
  line.push_back(count);
  line.push_back(interval_text(r.sum_rate));
  line.push_back(interval_text(r.crb_satisfaction));
  line.push_back(interval_text(r.energy_per_uav));
  line.push_back(std::to_string(r.not_ok));
  if (!r.target.empty()) line.push_back(r.target);
}

// The cells as aligned lines: the first `keys` columns and the algorithm
// read left to right, the numbers align right.
std::string aligned(const std::vector<std::vector<std::string>>& cells, std::size_t keys) {
  std::vector<std::size_t> width(cells.empty() ? 0 : cells[0].size(), 0);
  for (const auto& line : cells)
    for (std::size_t c = 0; c < line.size(); ++c)
      width[c] = std::max(width[c], display_width(line[c]));
  std::string out;
  for (const auto& line : cells) {
    std::string text;
    for (std::size_t c = 0; c < line.size(); ++c) {
      const std::string pad(width[c] - display_width(line[c]), ' ');
      text += c <= keys ? line[c] + pad : pad + line[c];
      if (c + 1 < line.size()) text += "  ";
    }
    while (!text.empty() && text.back() == ' ') text.pop_back();
    out += text + "\n";
  }
  return out;
}

nlohmann::json file_json(const ResultsSummary& summary, const std::string& path) {
  nlohmann::json j;
  j["file"] = path;
  j["job_file"] = summary.manifest.job_file_path;
  j["jobs"] = summary.jobs;
  j["done"] = summary.done;
  const params::PrecisionTarget& t = summary.manifest.precision;
  if (t.active())
    j["precision"] = {{"min", t.min}, {"max", t.max}, {"batch", t.batch}, {"ci_rel", t.ci_rel}};
  return j;
}

nlohmann::json status_json(const ResultsSummary& summary) {
  return summary.status ? nlohmann::json(algorithms::to_string(*summary.status))
                        : nlohmann::json(nullptr);
}

nlohmann::json row_json(const SummaryRow& r, const ResultsManifest& m, nlohmann::json values) {
  nlohmann::json row;
  row["point"] = r.point;
  row["values"] = std::move(values);
  row["algorithm"] = m.algorithms[static_cast<std::size_t>(r.algorithm)];
  row["jobs"] = r.jobs;
  row["n"] = r.n;
  row["sum_rate"] = interval_json(r.sum_rate);
  row["crb_satisfaction"] = interval_json(r.crb_satisfaction);
  row["energy_per_uav"] = interval_json(r.energy_per_uav);
  row["not_ok"] = r.not_ok;
  if (!r.target.empty()) row["target"] = r.target;
  return row;
}

}  // namespace

ResultsSummary summarize(const ResultsReader& reader,
                         std::optional<algorithms::JobStatus> only_status) {
  ResultsSummary out;
  out.manifest = reader.manifest();
  out.status = only_status;
  const ResultsManifest& m = out.manifest;
  const std::vector<std::uint8_t> done = reader.done();
  const std::vector<double> sum_rate = reader.scalar("sum_rate");
  const std::vector<double> crb = reader.scalar("crb_satisfaction");
  const std::vector<algorithms::JobStatus> status = reader.status();
  const FlatArray energy = reader.array_all("energy_per_uav");

  const std::size_t algorithms = m.algorithms.size();
  out.jobs = m.job_count();
  struct Samples {
    std::size_t jobs = 0;
    std::vector<double> sum_rate, crb, energy;
    std::size_t not_ok = 0;
  };
  std::vector<Samples> groups(m.point_count() * algorithms);
  for (std::size_t i = 0; i < out.jobs; ++i) {
    Samples& g = groups[static_cast<std::size_t>(m.job_point[i]) * algorithms +
                        static_cast<std::size_t>(m.job_algorithm[i])];
    ++g.jobs;
    if (done[i] == 0) continue;
    ++out.done;
    if (only_status && status[i] != *only_status) continue;
    g.sum_rate.push_back(sum_rate[i]);
    g.crb.push_back(crb[i]);
    const std::int64_t begin = energy.offsets[i], end = energy.offsets[i + 1];
    double total = 0;
    for (std::int64_t k = begin; k < end; ++k) total += energy.values[static_cast<std::size_t>(k)];
    // A point with no UAVs has no energy to average; 0 keeps the column finite.
    g.energy.push_back(end > begin ? total / static_cast<double>(end - begin) : 0.0);
    g.not_ok += status[i] != algorithms::JobStatus::ok;
  }

  std::map<std::size_t, double> t_by_n;  // the quantile costs O(n); compute once per n
  const auto t_for = [&](std::size_t n) {
    if (n < 2) return 0.0;
    auto it = t_by_n.find(n);
    if (it == t_by_n.end()) {
      it = t_by_n.emplace(n, student_t_quantile(0.975, static_cast<int>(n) - 1)).first;
    }
    return it->second;
  };
  std::vector<std::string> targets(m.point_count());
  if (m.precision.active()) {
    const PrecisionGrid grid{m.precision, m.point_count(), m.realizations, algorithms};
    for (std::size_t p = 0; p < targets.size(); ++p) {
      const PointPrecision state = point_precision(grid, p, done, sum_rate);
      targets[p] = state.met ? "met" : state.settled ? "max" : "running";
    }
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const Samples& s = groups[g];
    SummaryRow row;
    row.point = g / algorithms;
    row.algorithm = static_cast<int>(g % algorithms);
    row.jobs = s.jobs;
    row.n = s.sum_rate.size();
    const double t = t_for(row.n);
    row.sum_rate = mean_interval_with_t(s.sum_rate, t);
    row.crb_satisfaction = mean_interval_with_t(s.crb, t);
    row.energy_per_uav = mean_interval_with_t(s.energy, t);
    row.not_ok = s.not_ok;
    row.target = targets[row.point];
    out.rows.push_back(row);
  }
  return out;
}

std::string format_summary_table(const ResultsSummary& summary, const std::string& path) {
  const ResultsManifest& m = summary.manifest;
  std::vector<std::string> header;
  for (const SweptColumn& c : m.swept) header.push_back(c.key);
  const std::size_t keys = header.size();
  std::vector<std::vector<std::string>> cells{statistics_header(header, m.precision.active())};
  for (const SummaryRow& r : summary.rows) {
    std::vector<std::string> line;
    for (const SweptColumn& c : m.swept) line.push_back(swept_text(c, r.point));
    append_statistics(line, r, m);
    cells.push_back(std::move(line));
  }
  return header_line(summary, path) + "; " + kMeansOver + status_words(summary) + "\n" +
         aligned(cells, keys);
}

std::string format_stacked_table(const std::vector<ResultsSummary>& summaries,
                                 const std::vector<std::string>& paths,
                                 const std::vector<std::string>& provenance,
                                 const KeyColumns& keys) {
  std::vector<std::string> header = {"file"};
  for (const std::string& k : keys.keys()) header.push_back(k);
  bool precision = false;
  for (const ResultsSummary& s : summaries) precision = precision || s.manifest.precision.active();
  std::vector<std::vector<std::string>> cells{statistics_header(header, precision)};
  std::string out = std::to_string(summaries.size()) + " results files; " + kMeansOver +
                    (summaries.empty() ? "" : status_words(summaries[0])) + "\n";
  for (std::size_t f = 0; f < summaries.size(); ++f) {
    // Appended piecewise: GCC 12 warns (-Wrestrict) on "[" + to_string(...).
    out += '[';
    out += std::to_string(f + 1);
    out += "] " + header_line(summaries[f], paths[f]) + "\n";
    out += "    " + provenance[f] + "\n";
    for (const SummaryRow& r : summaries[f].rows) {
      std::vector<std::string> line = {std::to_string(f + 1)};
      for (std::size_t k = 0; k < keys.keys().size(); ++k)
        line.push_back(key_cell(keys.value(f, r.point, k), 6));
      append_statistics(line, r, summaries[f].manifest);
      if (precision && r.target.empty()) line.emplace_back("-");
      cells.push_back(std::move(line));
    }
  }
  return out + aligned(cells, header.size());
}

nlohmann::json summary_to_json(const ResultsSummary& summary, const std::string& path) {
  const ResultsManifest& m = summary.manifest;
  nlohmann::json j = file_json(summary, path);
  j["status"] = status_json(summary);
  j["swept_keys"] = nlohmann::json::array();
  for (const SweptColumn& c : m.swept) j["swept_keys"].push_back(c.key);
  j["rows"] = nlohmann::json::array();
  for (const SummaryRow& r : summary.rows) {
    nlohmann::json values = nlohmann::json::object();
    for (const SweptColumn& c : m.swept) values[c.key] = swept_json(c, r.point);
    j["rows"].push_back(row_json(r, m, std::move(values)));
  }
  return j;
}

nlohmann::json stacked_summary_to_json(const std::vector<ResultsSummary>& summaries,
                                       const std::vector<std::string>& paths,
                                       const KeyColumns& keys) {
  nlohmann::json j;
  j["files"] = nlohmann::json::array();
  j["status"] = summaries.empty() ? nlohmann::json(nullptr) : status_json(summaries[0]);
  j["keys"] = keys.keys();
  j["rows"] = nlohmann::json::array();
  for (std::size_t f = 0; f < summaries.size(); ++f) {
    j["files"].push_back(file_json(summaries[f], paths[f]));
    for (const SummaryRow& r : summaries[f].rows) {
      nlohmann::json values = nlohmann::json::object();
      for (std::size_t k = 0; k < keys.keys().size(); ++k)
        values[keys.keys()[k]] = keys.value(f, r.point, k);
      nlohmann::json row = row_json(r, summaries[f].manifest, std::move(values));
      row["file"] = f;
      j["rows"].push_back(std::move(row));
    }
  }
  return j;
}

}  // namespace isac::io
