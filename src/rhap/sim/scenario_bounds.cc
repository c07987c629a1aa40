#include "rhap/sim/scenario_bounds.h"

#include <algorithm>
#include <string>

#include "rhap/core/error.h"
#include "rhap/core/memory_budget.h"
#include "rhap/grid/geometry.h"

namespace rhap::sim {

void check_scenario_bounds(const io::Scenario& sc, bool rgbd_sensing, int jobs_at_once,
                           const ScenarioBounds& bounds) {
  const std::string& file = sc.file.empty() ? sc.name : sc.file;
  const auto count = [&](const char* key, size_t n, int max, const char* what) {
    check(n <= static_cast<size_t>(max), file,
          std::string(key) + ": " + std::to_string(n) + " " + what + "; allowed at most " +
              std::to_string(max) +
              " (each planning cycle predicts every person towards every goal)");
  };
  count("people", sc.people.size(), bounds.max_people, "people");
  count("person_goals", sc.person_goals_m.size(), bounds.max_person_goals, "goals");
  for (size_t i = 0; i < sc.people.size(); ++i)
    count(("people[" + std::to_string(i) + "].route").c_str(), sc.people[i].route_m.size(),
          bounds.max_route_points, "route points");
  // The grids one run holds at once, per voxel of the scene: the occupancy (1 B) and its signed
  // distance field (4 B); the floor's collapsed occupancy and field (1 + 4 B per column); with
  // RGB-D sensing the mapped voxel map (log-odds 4 B, raw and filtered occupancy 1 + 1 B, its
  // field 4 B) and its floor field.
  const grid::GridGeometry3& g = sc.scene.geometry;
  const uint64_t voxels = static_cast<uint64_t>(g.count());
  const uint64_t columns = static_cast<uint64_t>(g.size.x()) * static_cast<uint64_t>(g.size.y());
  const uint64_t jobs = static_cast<uint64_t>(std::max(1, jobs_at_once));
  MemoryBudget b(file + ": scene: a run on " + grid::describe(g) +
                 (jobs > 1 ? " (" + std::to_string(jobs) + " runs at once)" : ""));
  b.add("occupancy", voxels, 1, jobs).add("signed distance field", voxels, 4, jobs);
  b.add("floor occupancy and field", columns, 5, jobs);
  if (rgbd_sensing) {
    b.add("mapped voxels (log-odds, raw, filtered)", voxels, 6, jobs);
    b.add("mapped distance field", voxels, 4, jobs).add("mapped floor field", columns, 5, jobs);
  }
  b.check();
}

}  // namespace rhap::sim
