#include "engine/params/param_key.hpp"

#include <algorithm>
#include <cmath>

namespace isac::params {

namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

double to_linear(Scale scale, double x) {
  switch (scale) {
    case Scale::decibel:
      return db_to_linear(x);
    case Scale::dbm:
      return dbm_to_watts(x);
    case Scale::linear:
      break;
  }
  return x;
}

double from_linear(Scale scale, double x) {
  switch (scale) {
    case Scale::decibel:
      return 10.0 * std::log10(x);
    case Scale::dbm:
      return 10.0 * std::log10(x) + 30.0;
    case Scale::linear:
      break;
  }
  return x;
}

ParamValue reals(std::initializer_list<double> xs) {
  std::vector<ParamValue> items;
  for (const double x : xs) items.push_back(ParamValue::of_real(x));
  return ParamValue::of_array(std::move(items));
}

bool any_array(const std::vector<ParamValue>& items) {
  return std::any_of(items.begin(), items.end(),
                     [](const ParamValue& e) { return e.kind == ParamValue::Kind::array; });
}

}  // namespace

bool NumberRange::contains(double x) const {
  if (!std::isfinite(x)) return false;
  if (lo_open ? !(x > lo) : !(x >= lo)) return false;
  if (hi_open ? !(x < hi) : !(x <= hi)) return false;
  return true;
}

std::string NumberRange::describe() const {
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  auto num = [](double x) {
    // Integral bounds print without ".0": they bound integers as well as reals.
    if (std::abs(x) < 1e15 && x == std::floor(x)) return std::to_string(static_cast<long long>(x));
    return real_text(x);
  };
  if (has_lo && has_hi)
    return std::string("in ") + (lo_open ? "(" : "[") + num(lo) + ", " + num(hi) +
           (hi_open ? ")" : "]");
  if (has_lo) return (lo_open ? "> " : ">= ") + num(lo);
  if (has_hi) return (hi_open ? "< " : "<= ") + num(hi);
  return "finite";
}

ParamShape ParamKey::shape() const {
  return std::visit(Overloaded{
                        [](std::monostate) { return ParamShape::choice; },
                        [](FieldRef<model::CommStep>) { return ParamShape::choice; },
                        [](FieldRef<int>) { return ParamShape::count; },
                        [](FieldRef<double>) { return ParamShape::real; },
                        [](FieldRef<std::vector<int>>) { return ParamShape::per_uav_counts; },
                        [](FieldRef<model::Vec3>) { return ParamShape::position; },
                        [](FieldRef<std::vector<model::Point2>>) { return ParamShape::centres; },
                    },
                    field);
}

void ParamKey::apply(const ParamValue& v, model::ScenarioParams& p) const {
  std::visit(Overloaded{
                 [](std::monostate) {},
                 [&](FieldRef<model::CommStep> f) {
                   const auto at = std::find(choices.begin(), choices.end(), v.text);
                   f(p) = static_cast<model::CommStep>(at - choices.begin());
                 },
                 [&](FieldRef<int> f) { f(p) = static_cast<int>(v.integer); },
                 [&](FieldRef<double> f) { f(p) = to_linear(scale, v.real); },
                 [&](FieldRef<std::vector<int>> f) {
                   std::vector<int>& out = f(p);
                   out.clear();
                   for (const ParamValue& e : v.items) out.push_back(static_cast<int>(e.integer));
                 },
                 [&](FieldRef<model::Vec3> f) {
                   f(p) = {v.items[0].real, v.items[1].real, v.items[2].real};
                 },
                 [&](FieldRef<std::vector<model::Point2>> f) {
                   std::vector<model::Point2>& out = f(p);
                   out.clear();
                   for (const ParamValue& e : v.items)
                     out.push_back({e.items[0].real, e.items[1].real});
                 },
             },
             field);
}

ParamValue ParamKey::read(const model::ScenarioParams& params) const {
  model::ScenarioParams p = params;  // the field references need a mutable object
  return std::visit(
      Overloaded{
          [&](std::monostate) { return ParamValue::of_string(choices.front()); },
          [&](FieldRef<model::CommStep> f) {
            return ParamValue::of_string(choices[static_cast<std::size_t>(f(p))]);
          },
          [&](FieldRef<int> f) { return ParamValue::of_integer(f(p)); },
          [&](FieldRef<double> f) { return ParamValue::of_real(from_linear(scale, f(p))); },
          [&](FieldRef<std::vector<int>> f) {
            std::vector<ParamValue> items;
            for (const int n : f(p)) items.push_back(ParamValue::of_integer(n));
            return ParamValue::of_array(std::move(items));
          },
          [&](FieldRef<model::Vec3> f) {
            const model::Vec3 o = f(p);
            return reals({o.x, o.y, o.z});
          },
          [&](FieldRef<std::vector<model::Point2>> f) {
            std::vector<ParamValue> items;
            for (const model::Point2& c : f(p)) items.push_back(reals({c.x, c.y}));
            return ParamValue::of_array(std::move(items));
          },
      },
      field);
}

double db_to_linear(double db) {
  return std::pow(10.0, db / 10.0);
}
double dbm_to_watts(double dbm) {
  return std::pow(10.0, (dbm - 30.0) / 10.0);
}

bool is_sweep(const ParamKey& key, const ParamValue& v) {
  if (v.kind != ParamValue::Kind::array) return false;
  switch (key.shape()) {
    case ParamShape::count:
    case ParamShape::real:
    case ParamShape::choice:
      return true;
    case ParamShape::per_uav_counts:
    case ParamShape::position:
      return any_array(v.items);
    case ParamShape::centres:
      return std::any_of(v.items.begin(), v.items.end(), [](const ParamValue& e) {
        return e.kind == ParamValue::Kind::array && any_array(e.items);
      });
  }
  return false;
}

}  // namespace isac::params
