// Registers the generated model iiwa14 with the cell.
#include "cfik/model/iiwa14.hpp"
#include "model_info.hpp"

namespace cfik::cell {

ArmModelInfo make_iiwa14() {
  namespace m = ::cfik::model::iiwa14;
  ArmModelInfo info = chain_info<m::Chain>("iiwa14");
  info.sets = {CFIK_CELL_SET_VIEW(m, dense)};
  add_controller<m::Chain, m::spheres_dense::Set>(info);
  return info;
}

}  // namespace cfik::cell
