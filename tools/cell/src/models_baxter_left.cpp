// Registers the generated model baxter_left with the cell.
#include "cfik/model/baxter_left.hpp"
#include "model_info.hpp"

namespace cfik::cell {

ArmModelInfo make_baxter_left() {
  namespace m = ::cfik::model::baxter_left;
  ArmModelInfo info = chain_info<m::Chain>("baxter_left");
  info.sets = {CFIK_CELL_SET_VIEW(m, compact), CFIK_CELL_SET_VIEW(m, gripper), CFIK_CELL_SET_VIEW(m, compact_gripper), CFIK_CELL_SET_VIEW(m, arm_gripper),
               CFIK_CELL_SET_VIEW(m, dense), CFIK_CELL_SET_VIEW(m, dense_gripper)};
  add_controller<m::Chain, m::spheres_compact::Set>(info);
  add_controller<m::Chain, m::spheres_arm_gripper::Set>(info);
  return info;
}

}  // namespace cfik::cell
