// Registers the generated model iiwa7 with the cell.
#include "cfik/model/iiwa7.hpp"
#include "model_info.hpp"

namespace cfik::cell {

ArmModelInfo make_iiwa7() {
  namespace m = ::cfik::model::iiwa7;
  ArmModelInfo info = chain_info<m::Chain>("iiwa7");
  info.sets = {CFIK_CELL_SET_VIEW(m, compact), CFIK_CELL_SET_VIEW(m, dense)};
  add_controller<m::Chain, m::spheres_compact::Set>(info);
  add_controller<m::Chain, m::spheres_dense::Set>(info);
  return info;
}

}  // namespace cfik::cell
