// Compiles the velocity-obstacle headers and the scene with the firmware's strict warnings, for
// float and double. Nothing here is linked into users.
#include "cfik/scene.hpp"
#include "cfik/vo/neighbour.hpp"
#include "cfik/vo/sphere_box.hpp"
#include "cfik/vo/sphere_cylinder.hpp"
#include "cfik/vo/sphere_sphere.hpp"

namespace cfik::vo {

#define CFIK_VO_INSTANTIATE(S)                                                                    \
  template PsiPair<S> sphere_sphere<S>(const Vec3<S>&, S, const Vec3<S>&, S) noexcept;           \
  template PsiStatic<S> sphere_box<S>(const Vec3<S>&, S, const Vec3<S>&, const Pose<S>&,         \
                                      const Vec3<S>&, S) noexcept;                                \
  template PsiStatic<S> sphere_cylinder<S>(const Vec3<S>&, S, const Vec3<S>&, const Pose<S>&, S, \
                                           S, S) noexcept;                                        \
  template bool in_neighbour_region<S>(S, S, S, S, S, S) noexcept;

CFIK_VO_INSTANTIATE(float)
CFIK_VO_INSTANTIATE(double)
#undef CFIK_VO_INSTANTIATE

}  // namespace cfik::vo

namespace cfik {

template class Scene<float>;
template class Scene<double>;
template class Scene<double, 4, 1, 1>;

}  // namespace cfik
