// A plan as an animated GIF (`mamp render scene.yaml --plan plan.json -o plan.gif`), for slides
// and papers: each frame drawn as `mamp render --at` draws one instant, encoded with giflib.
#pragma once

#include <string>

#include "mamp/sequencing/plan.h"

namespace mamp::render {

struct AnimationOptions {
  double framesPerSecond = 10;  // of the GIF; 1-50 (GIF delays are whole centiseconds)
  double speed = 1.0;           // plan seconds per second of the GIF
  double widthPixels = 640;     // about this wide
  double holdSeconds = 1.0;     // the last frame stays this long before the loop restarts
};

inline constexpr int kMaxAnimationFrames = 5000;

/// The number of frames the options give for the plan (the last one at the makespan).
int animationFrameCount(const sequencing::Plan& plan, const AnimationOptions& options);

/// Writes the animation to `path` (a looping GIF); OutputFileError when it cannot.
void writePlanAnimation(const Scene& scene, const sequencing::Plan& plan, const std::string& path,
                        const AnimationOptions& options = {});

}  // namespace mamp::render
