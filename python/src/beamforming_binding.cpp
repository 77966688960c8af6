// isac._core.beamforming: bfwot's FP beamforming on a trajectory the caller
// gives, scored by the engine (algorithms::beamform_trajectory). The
// parameters come as job-file text through the job-file reader, and the
// realization from (seed, index) as `isac run` draws it, so that on the
// straight line the result is the `bfwot` job's to the last bit.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/complex.h>
#include <pybind11/numpy.h>

#include "engine/algorithms/bfwot.hpp"
#include "engine/algorithms/solution_metrics.hpp"
#include "engine/catalog/algorithm_catalog.hpp"
#include "engine/io/results_layout.hpp"
#include "engine/scenario/realization.hpp"
#include "engine/sweep/job_file.hpp"
#include "python/src/bindings.hpp"

namespace isac::python {

namespace py = pybind11;

namespace {

using Positions = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::string shape_text(const std::vector<py::ssize_t>& shape) {
  std::string out = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) out += (i ? ", " : "") + std::to_string(shape[i]);
  return out + (shape.size() == 1 ? ",)" : ")");
}

const model::ScenarioParams& single_point(const params::SweepPlan& plan, const std::string& where) {
  if (plan.points.size() == 1) return plan.points[0].params;
  std::string keys;
  for (const std::string& k : plan.swept_keys) keys += (keys.empty() ? "" : ", ") + k;
  throw sweep::JobFileError({where + ": beamforming takes one parameter point, but " + keys +
                             (plan.swept_keys.size() == 1 ? " is" : " are") + " swept (" +
                             std::to_string(plan.points.size()) + " points)"});
}

model::Trajectory to_trajectory(const Positions& xyz, const model::ScenarioParams& p) {
  const std::vector<py::ssize_t> expected = {p.uavs, p.slots + 1, 3};
  const std::vector<py::ssize_t> got(xyz.shape(), xyz.shape() + xyz.ndim());
  if (got != expected)
    throw std::invalid_argument("trajectory has shape " + shape_text(got) +
                                "; the params need (uavs, slots + 1, 3) = " + shape_text(expected));
  const auto v = xyz.unchecked<3>();
  model::Trajectory t;
  t.uav.assign(p.uavs, model::Path(p.slots + 1));
  for (int u = 0; u < p.uavs; ++u)
    for (int n = 0; n <= p.slots; ++n) {
      const model::Vec3 o{v(u, n, 0), v(u, n, 1), v(u, n, 2)};
      if (!std::isfinite(o.x) || !std::isfinite(o.y) || !std::isfinite(o.z) || !(o.z > 0))
        throw std::invalid_argument("trajectory[" + std::to_string(u) + ", " + std::to_string(n) +
                                    "] is not a finite position above the ground (z > 0)");
      t.uav[u][n] = o;
    }
  return t;
}

py::array_t<double> shaped(const std::vector<double>& values, std::vector<py::ssize_t> shape) {
  py::array_t<double> out(shape);
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

py::array_t<int> indices(const std::vector<int>& values) {
  return py::array_t<int>(static_cast<py::ssize_t>(values.size()), values.data());
}

py::dict beamforming(const std::string& job_text, const std::string& where, const Positions& xyz,
                     int realization) {
  if (realization < 0)
    throw std::invalid_argument("realization must be >= 0, got " + std::to_string(realization));
  const params::SweepPlan plan = sweep::parse_job_file(job_text, where, catalog::algorithm_names());
  const model::ScenarioParams& p = single_point(plan, where);
  const model::Trajectory trajectory = to_trajectory(xyz, p);
  scenario::Realization r;
  algorithms::BeamformedTrajectory bf;
  std::vector<model::SlotChannels> channels;
  {
    const py::gil_scoped_release release;
    r = scenario::make_realization(p, plan.seed, realization);
    bf = algorithms::beamform_trajectory(p, r, trajectory);
    // Again, for the powers below: beamform_trajectory keeps its own.
    channels = algorithms::trajectory_channels(p, r, trajectory);
  }
  const algorithms::JobResult& res = bf.result;

  py::dict out;
  for (const io::layout::ScalarField& f : io::layout::scalar_fields()) out[f.name] = f.get(res);
  out["status"] = algorithms::to_string(res.status);
  params::JobShapes shapes;
  shapes.uavs = p.uavs;
  shapes.slots = p.slots;
  shapes.users = p.total_users();
  shapes.targets = p.total_targets();
  shapes.history_capacity = static_cast<int>(res.history.size());
  for (const io::layout::ArrayField& f : io::layout::array_fields()) {
    const io::layout::ArrayShape s = f.shape(shapes);
    out[f.name] = shaped(f.get(res), std::vector<py::ssize_t>(s.begin(), s.begin() + f.rank));
  }

  const py::ssize_t slots = p.slots, m = p.antennas, users = shapes.users, targets = shapes.targets;
  py::array_t<std::complex<double>> user_beams({slots, m, users});
  py::array_t<std::complex<double>> sensing({slots, targets, m, m});
  py::array_t<double> powers({slots, static_cast<py::ssize_t>(p.uavs)});
  auto g = user_beams.mutable_unchecked<3>();
  auto s = sensing.mutable_unchecked<4>();
  auto w = powers.mutable_unchecked<2>();
  for (int n = 0; n < p.slots; ++n) {
    const model::SlotBeams& b = bf.beams[n];
    for (py::ssize_t i = 0; i < m; ++i)
      for (py::ssize_t v = 0; v < users; ++v) g(n, i, v) = b.user(i, v);
    for (py::ssize_t k = 0; k < targets; ++k)
      for (py::ssize_t i = 0; i < m; ++i)
        for (py::ssize_t j = 0; j < m; ++j) s(n, k, i, j) = b.target[k](i, j);
    const model::SlotMetrics metrics =
        model::evaluate_slot(channels[n], b, r.nodes, p.uavs, p.noise_power, p.slot_duration());
    for (int u = 0; u < p.uavs; ++u) w(n, u) = metrics.power[u];
  }
  out["user_beams"] = user_beams;
  out["sensing_covariances"] = sensing;
  out["slot_powers"] = powers;
  out["user_uav"] = indices(r.nodes.user_uav);
  out["target_uav"] = indices(r.nodes.target_uav);
  return out;
}

}  // namespace

void bind_beamforming(py::module_& m) {
  m.def("beamforming", &beamforming, py::arg("job_text"), py::arg("where"), py::arg("trajectory"),
        py::arg("realization"),
        "bfwot's beamforming and scoring on a given trajectory (U, N+1, 3) for the single "
        "point of job_text (named `where` in messages) and realization `realization`.");
}

}  // namespace isac::python
