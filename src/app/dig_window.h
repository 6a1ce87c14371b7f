// The part of the bin a dig happens in, framed by `render.camera: dig_window` (the paper's
// Figure 10 shows the bucket and the pile, not the empty bin around them). Computed from
// the scene's geometry and the dig's start, so it is the same for every frame of a record,
// for a resumed run and for `bucketdem render`:
//   x: from the back of the bucket at its start pose to the outer face of the pile box's
//      back plate (the pile, the slope in front of it and the push, which stops at the pile);
//   z: from the underside of the bin's floor to the pile's height plus the bucket's largest
//      extent in the x-z plane (the curled bucket lifted clear of the pile), at least to the
//      top of the bucket at its start.
#pragma once

#include "app/run_settings.h"
#include "render/render_settings.h"
#include "scene/planar_pose.h"

namespace app {

render::ViewWindow dig_window_m(const scene::BinBodies& bin, double pile_height_m,
                                const dem::ConvexPolyhedron& bucket_hull, const scene::PlanarPose& start);

// settings with view.window_m set to the dig's window when render.camera is dig_window
// (left as they are for every other camera)
RenderOutputSettings with_dig_window(RenderOutputSettings settings, const RunSettings& run,
                                     const scene::PlanarPose& start);

}  // namespace app
