// Layer<Voxel> is a header-only template; this file keeps the maps library non-empty until the
// concrete layers land, and instantiates the template once to catch errors early.
#include "scx/maps/layer.h"

namespace scx::maps {
template class Layer<float>;
}  // namespace scx::maps
