#include "tests/engine/io/results_fixtures.hpp"
#include "engine/catalog/algorithm_catalog.hpp"

#include <numeric>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <cstring>
#include <map>
#include <stdexcept>

#include "engine/io/hdf5_datasets.hpp"
#include "engine/io/hdf5_handle.hpp"

namespace isac::io::test {

TempDir::TempDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "isac_io_XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

namespace {

std::vector<std::string> test_algorithms() {
  // Whatever the registry knows, at least two entries so that the algorithm
  // index matters (the same name twice is a legal plan).
  std::vector<std::string> names = catalog::algorithm_names();
  if (names.size() == 1) names.push_back(names.front());
  return names;
}

params::ParameterPoint make_point(int uavs, int slots, std::vector<int> targets,
                                  const std::string& targets_text) {
  params::ParameterPoint p;
  p.params.uavs = uavs;
  p.params.slots = slots;
  p.params.users_per_uav = std::vector<int>(static_cast<std::size_t>(uavs), 2);
  p.params.targets_per_uav = std::move(targets);
  p.swept_values = {std::to_string(uavs), targets_text};
  p.json = "{\"uavs\": " + std::to_string(uavs) + ", \"slots\": " + std::to_string(slots) +
           ", \"targets_per_uav\": " + targets_text + "}";
  return p;
}

}  // namespace

params::SweepPlan make_plan(int realizations, const std::string& job_text) {
  params::SweepPlan plan;
  plan.job_file_path = "experiments/test/io.toml";
  plan.job_file_text = job_text;
  plan.job_file_hash = fnv1a(job_text);
  plan.seed = 7;
  plan.realizations = realizations;
  plan.algorithms = test_algorithms();
  plan.swept_keys = {"uavs", "targets_per_uav"};
  plan.points.push_back(make_point(2, 4, {1, 2}, "[1, 2]"));
  plan.points.push_back(make_point(3, 5, {2, 1, 1}, "[2, 1, 1]"));
  plan.points.push_back(make_point(1, 3, {3}, "[3]"));
  return plan;
}

algorithms::JobResult make_result(const params::SweepPlan& plan, std::size_t index) {
  const params::JobShapes s = plan.shapes(index);
  const double i = static_cast<double>(index);
  algorithms::JobResult r;
  r.sum_rate = 10.0 + 0.5 * i + 1.0 / (i + 3.0);
  r.mean_spectral_efficiency = r.sum_rate / 7.0;
  r.crb_satisfaction = std::fmod(0.37 * i, 1.0);
  r.worst_crb_margin = -0.1 * i + 1e-3;
  r.violations = {1e-9 * i, 2e-9 * i, 0.5 + i, 0.25 * i, 1.0 / (i + 1.0), 3.0 * i};
  r.rank_ratio = 1e-3 * i;
  r.infeasible_pairs = static_cast<int>(index % 5);
  r.status = static_cast<algorithms::JobStatus>(index % 4);
  r.wall_time_s = 0.001 * (i + 1.0);
  const auto fill = [&](std::size_t n, double base) {
    std::vector<double> v(n);
    for (std::size_t k = 0; k < n; ++k) v[k] = base + i + 1e-3 * static_cast<double>(k);
    return v;
  };
  r.energy_per_uav = fill(static_cast<std::size_t>(s.uavs), 4.0e4);
  r.trajectory = fill(static_cast<std::size_t>(s.uavs * (s.slots + 1) * 3), 100.0);
  r.slot_rates = fill(static_cast<std::size_t>(s.slots), 2.0);
  r.slot_crbs = fill(static_cast<std::size_t>(s.slots * s.targets), 1e-7);
  r.users = fill(static_cast<std::size_t>(s.users * 2), 50.0);
  r.targets = fill(static_cast<std::size_t>(s.targets * 2), 70.0);
  const auto capacity = static_cast<std::size_t>(s.history_capacity);
  r.history = fill(index % (capacity + 1), -5.0);
  r.learned_trajectory = fill(static_cast<std::size_t>(s.uavs * (s.slots + 1) * 3), 90.0);
  r.learned_sum_rate = 0.9 * r.sum_rate;
  return r;
}

std::vector<std::size_t> range(std::size_t begin, std::size_t end) {
  std::vector<std::size_t> v(end - begin);
  std::iota(v.begin(), v.end(), begin);
  return v;
}

std::vector<JobRecord> make_records(const params::SweepPlan& plan,
                                    const std::vector<std::size_t>& indices) {
  std::vector<JobRecord> records;
  for (std::size_t i : indices) records.emplace_back(i, make_result(plan, i));
  return records;
}

void require_same_result(const algorithms::JobResult& a, const algorithms::JobResult& b) {
  REQUIRE(a.sum_rate == b.sum_rate);
  REQUIRE(a.mean_spectral_efficiency == b.mean_spectral_efficiency);
  REQUIRE(a.crb_satisfaction == b.crb_satisfaction);
  REQUIRE(a.worst_crb_margin == b.worst_crb_margin);
  REQUIRE(a.violations.power == b.violations.power);
  REQUIRE(a.violations.energy == b.violations.energy);
  REQUIRE(a.violations.speed == b.violations.speed);
  REQUIRE(a.violations.altitude == b.violations.altitude);
  REQUIRE(a.violations.separation == b.violations.separation);
  REQUIRE(a.violations.endpoints == b.violations.endpoints);
  REQUIRE(a.rank_ratio == b.rank_ratio);
  REQUIRE(a.infeasible_pairs == b.infeasible_pairs);
  REQUIRE(a.status == b.status);
  REQUIRE(a.wall_time_s == b.wall_time_s);
  REQUIRE(a.energy_per_uav == b.energy_per_uav);
  REQUIRE(a.trajectory == b.trajectory);
  REQUIRE(a.slot_rates == b.slot_rates);
  REQUIRE(a.slot_crbs == b.slot_crbs);
  REQUIRE(a.users == b.users);
  REQUIRE(a.targets == b.targets);
  REQUIRE(a.history == b.history);
  REQUIRE(a.learned_sum_rate == b.learned_sum_rate);
  REQUIRE(a.learned_trajectory == b.learned_trajectory);
}

namespace {

herr_t collect_dataset(hid_t, const char* name, const H5O_info_t* info, void* out) {
  if (info->type == H5O_TYPE_DATASET) static_cast<std::vector<std::string>*>(out)->push_back(name);
  return 0;
}

std::vector<std::string> dataset_names(hid_t file) {
  std::vector<std::string> names;
  REQUIRE(H5Ovisit2(file, H5_INDEX_NAME, H5_ITER_INC, collect_dataset, &names, H5O_INFO_BASIC) >=
          0);
  return names;
}

// The dataset's contents as bytes of its native type, strings as text.
std::string dataset_bytes(hid_t file, const std::string& path, const std::string& name) {
  if (is_string_dataset(file, path, name)) {
    const DatasetHandle d = open_dataset(file, path, name);
    std::string joined;
    if (dataset_dims(d, path, name).empty()) return read_string_scalar(file, path, name);
    for (const std::string& s : read_string_list(file, path, name)) joined += s + '\0';
    return joined;
  }
  const DatasetHandle d = open_dataset(file, path, name);
  const DatatypeHandle stored(H5Dget_type(d.get()), name, "H5Dget_type");
  const DatatypeHandle native(H5Tget_native_type(stored.get(), H5T_DIR_ASCEND), name,
                              "H5Tget_native_type");
  std::size_t elements = 1;
  for (hsize_t n : dataset_dims(d, path, name)) elements *= n;
  std::string bytes(elements * H5Tget_size(native.get()), '\0');
  if (!bytes.empty()) {
    REQUIRE(H5Dread(d.get(), native.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()) >= 0);
  }
  return bytes;
}

}  // namespace

std::size_t require_same_datasets(const std::string& a, const std::string& b) {
  const FileHandle fa(H5Fopen(a.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), a, "H5Fopen");
  const FileHandle fb(H5Fopen(b.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), b, "H5Fopen");
  std::vector<std::string> names = dataset_names(fa.get());
  REQUIRE(names == dataset_names(fb.get()));
  std::size_t compared = 0;
  for (const std::string& name : names) {
    if (name.rfind("timing/", 0) == 0 || name.rfind("provenance/", 0) == 0) continue;
    INFO("dataset /" << name);
    REQUIRE(dataset_bytes(fa.get(), "/" + name, a) == dataset_bytes(fb.get(), "/" + name, b));
    ++compared;
  }
  return compared;
}

}  // namespace isac::io::test
