// The rig table: rigs(), find_rig(). A new rig is one file in this folder and one line below;
// the order is the one --help and rigs() list.
#include "rig_list.hpp"

namespace demcal::calib {

const std::vector<Rig>& rigs() {
  static const std::vector<Rig> table = {
      sliding_rig(),
      rolling_rig(),
      drop_rig(),
      repose_rig(),
  };
  return table;
}

const Rig* find_rig(std::string_view kind) {
  for (const Rig& r : rigs())
    if (r.kind == kind) return &r;
  return nullptr;
}

}  // namespace demcal::calib
