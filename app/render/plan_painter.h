// Drawing a plan as a sheet of snapshots, in the manner of the paper's Figs. 3 and 4: each panel
// shows the scene at one instant (arms, objects, goals), the panels following the plan in time.
#pragma once

#include <string>

#include "mamp/sequencing/plan.h"
#include "render/canvas.h"

namespace mamp::render {

struct SnapshotOptions {
  int panels = 12;
  int columns = 3;
  double panelPixels = 520;  // width of one panel
};

/// Picks the panel instants (the start, every event, the end, then the longest gaps halved until
/// there are `panels`), draws them and writes `path` (.png or .svg).
void paintPlanSnapshots(const Scene& scene, const sequencing::Plan& plan, const std::string& path,
                        const SnapshotOptions& options = {});

/// The plan at `t` (the frame at or just before it) with a caption, on `canvas`.
void paintPlanInstant(Canvas& canvas, const Scene& scene, const sequencing::Plan& plan, double t);

/// One instant of the plan drawn alone (the frame at or just before `t`).
void paintPlanFrame(const Scene& scene, const sequencing::Plan& plan, double t,
                    const std::string& path);

}  // namespace mamp::render
