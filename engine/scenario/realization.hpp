#pragma once
// One Monte-Carlo realization: where users and targets are and every fading
// draw of every slot. A pure function of (parameters, seed, realization index).
#include <cstdint>
#include <vector>

#include "engine/model/slot.hpp"
#include "engine/scenario/random_stream.hpp"

namespace isac::scenario {

struct Realization {
  // The key it was made from: algorithms that draw random numbers of their
  // own (the learners' seeds) derive them from it, never from the thread or
  // the job's position in a batch.
  std::uint64_t seed = 0;
  int index = 0;
  model::GroundNodes nodes;
  std::vector<model::SlotFading> slots;  // [N]; users and targets are static
};

// Stream paths use (realization, tag, owning UAV, local index within that UAV,
// ...), never the parameter point: realization r has the same users, targets
// and fading for every algorithm and every CRB threshold or power level, and
// a UAV's users keep their draws when another UAV's user count changes.
Realization make_realization(const model::ScenarioParams& p, std::uint64_t seed, int realization);

// A point uniform in the disc of `radius` around `centre`, clipped to the area.
model::Point2 draw_in_disc(RandomStream& s, const model::Point2& centre, double radius,
                           double area_size);

}  // namespace isac::scenario
