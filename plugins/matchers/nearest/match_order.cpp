#include "match_order.hpp"

#include "matched_nodes.hpp"

#include <basinmesh/data/plane.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace basinmesh::matching {

std::vector<const FaultPath*> junction_order(const std::vector<FaultPath>& paths, const BasinModel& model,
                                             const std::string& where) {
  std::vector<const FaultPath*> order, left;
  for (const auto& p : paths) left.push_back(&p);
  std::set<std::int32_t> done;
  auto ready = [&](const FaultPath* p) {
    return (p->ends_on == BorderTag::kNone || done.count(p->ends_on)) &&
           (p->starts_on == BorderTag::kNone || done.count(p->starts_on));
  };
  while (!left.empty()) {
    const auto next = std::find_if(left.begin(), left.end(), ready);
    if (next == left.end())
      throw std::invalid_argument(where + ": fault " +
                                  model.faults.at(static_cast<std::size_t>(left.front()->fault)).name +
                                  " ends on faults that end on it in turn (a ring of junctions): not supported yet");
    order.push_back(*next);
    const std::int32_t fault = (*next)->fault;
    left.erase(next);
    if (std::none_of(left.begin(), left.end(), [&](const FaultPath* p) { return p->fault == fault; }))
      done.insert(fault);  // once every path of it is matched
  }
  return order;
}

double path_length(const Polyline2& path) {
  double s = 0;
  for (std::size_t k = 1; k < path.points.size(); ++k) s += plane::distance(path.points[k - 1], path.points[k]);
  return s;
}

SharedReferences shared_references(const UnfoldedModel& unfolded, const BasinModel& model) {
  SharedReferences out;
  const std::size_t nh = unfolded.horizons.size();
  std::map<std::int32_t, double> reach;
  for (std::size_t h = 0; h < nh; ++h)
    for (const auto& path : unfolded.horizons[h].fault_paths) {
      auto [it, fresh] = out.horizon.emplace(path.fault, h);
      const auto middle = static_cast<double>(nh - 1) / 2;
      const double l = path_length(path.path);
      if (path.ends_inside) {
        if (fresh || l > reach[path.fault]) {
          it->second = h;
          reach[path.fault] = l;
        }
      } else if (!fresh &&
                 std::abs(static_cast<double>(h) - middle) < std::abs(static_cast<double>(it->second) - middle)) {
        it->second = h;
      }
    }
  for (std::size_t h = 0; h < nh; ++h)
    for (const auto& path : unfolded.horizons[h].fault_paths)
      if (path.ends_on != BorderTag::kNone) out.ends_on[path.fault] = path.ends_on;
  for (const auto& [f, h] : out.horizon)
    if (!out.ends_on.count(f)) out.order.push_back(f);
  auto name = [&](std::int32_t f) { return model.faults.at(static_cast<std::size_t>(f)).name; };
  for (const auto& [f, g] : out.ends_on) {
    if (out.ends_on.count(g))
      throw SharedChainsFold("fault " + name(f) + " ends on fault " + name(g) +
                             ", which ends on another fault too: placement shared does not place such faults yet "
                             "(placement per_horizon does)");
    out.horizon[f] = out.horizon.at(g);
    out.order.push_back(f);
  }
  return out;
}

}  // namespace basinmesh::matching
