#pragma once
// The action map and the projection of the UAV environment (docs/model.md §6.6).
//
// A UAV's action (a_h, heading, H) in the tanh box [-1, 1]^3 maps to a
// horizontal speed in [speed_min, speed_max], a heading in
// [-heading_max, heading_max] relative to the direction o_0 -> o_f, and an
// altitude in [altitude_min, altitude_max]; the desired waypoint is one slot
// of flight at that speed and heading, at that altitude.
//
// The projection returns the point nearest the desired waypoint in the set
// from which o_f can still be reached: altitude within (8g), one step of at
// most speed_max_3d * tau (8e), and within (slots left) * speed_max_3d * tau
// of o_f, so that the last slot lands exactly on o_f (8f). Every point of the
// set keeps the next step's set non-empty, so any action sequence yields a
// feasible trajectory.
#include <vector>

#include "engine/model/params.hpp"

namespace isac::trajectory {

// The desired waypoint of one UAV for the action a[0..2] in [-1, 1]^3
// (values outside are clipped).
model::Vec3 action_to_waypoint(const model::Vec3& from, const float* action,
                               const model::ScenarioParams& p);

// The inverse of action_to_waypoint: the action in [-limit, limit]^3 whose
// desired waypoint from `from` is `to` when the step is in the action's
// range, otherwise each component clipped (speed, heading relative to
// o_0 -> o_f, altitude). limit < 1 keeps the action inside the open range of
// a tanh policy, so a policy can learn it (demonstrations of a trajectory).
void waypoint_to_action(const model::Vec3& from, const model::Vec3& to,
                        const model::ScenarioParams& p, float limit, float* action);

// The projected waypoint after `from`, with `slots_left` slots remaining after
// this one (0: this step must end on o_f, which it returns exactly).
// `reach_margin` (metres, at most the step a_max tau) shrinks the reach ball
// while two or more slots remain: the point must lie within
// slots_left * a_max tau - reach_margin of o_f. UAVs given margins d_min
// apart are then d_min apart whenever they all ride their reach boundaries
// (their distances to o_f differ by the margins), which is where the
// separation shifts of the environment cannot help; `from` must meet the
// margin of its own slot (the start does if reach_margins below allows it).
// `previous` (optional) is the waypoint before `from`: where the step
// previous -> from moves horizontally, the projection also keeps the heading
// change within heading_change_max (the angle between the two horizontal
// steps, docs/model.md §6.7) whenever a point of the set meets it; where
// none does (o_f lies behind the allowed turn) the bound gives way to (8e)-(8g).
model::Vec3 project_waypoint(const model::Vec3& from, const model::Vec3& desired, int slots_left,
                             const model::ScenarioParams& p, const model::Vec3* previous = nullptr,
                             double reach_margin = 0.0);

// The reach margins of the U UAVs: u * spacing, with spacing 1.2 d_min
// where that fits: the largest margin is at most one step a_max tau and at
// most the slack N a_max tau - |o_f - o_0| (o_f stays reachable from o_0).
std::vector<double> reach_margins(const model::ScenarioParams& p);

// True if o_f is reachable from o_0 in N slots at speed_max_3d: the condition
// for the projection's set to be non-empty at every step.
bool endpoints_reachable(const model::ScenarioParams& p);

}  // namespace isac::trajectory
