#pragma once
// Headless rendering shared by --headless (one picture) and --batch (many): a frame of the
// explorer into the bound OffscreenTarget, and the batch loop over a jobs file.
#include "BatchJobs.h"
#include "Explorer.h"

#include <string>

namespace explorer {

// Draws APP's scene into the bound framebuffer, with UI the panel, and the slice view when it
// is open (both ImGui: the caller has called imguiInit). ImGui sizes auto-fit windows on the
// first frame, so with ImGui three frames are drawn.
void drawHeadlessFrames(Explorer& app, int w, int h, bool ui);

// "AZIMUTH,ELEVATION,OFFSET" (--clip) into C, switching clipping on; throws InputError.
void parseClipPlane(const std::string& s, ClipPlaneSettings& c);

struct BatchOptions {
    std::string jobsPath;
    ExplorerOptions base;   // the command line's options: every job's defaults
    std::string outputDir;  // --output-dir if given; else the file's output_dir, else "."
    int width = 1280, height = 800;  // --size, --msaa, --transparent for jobs without their own
    int msaa = 0;
    bool transparent = false;
};

// Renders every job of the file in the current context (one OSMesa context for all), reusing
// the pipeline's stages from one job to the next. Progress and every failed or skipped job
// are one line each on stderr. Returns 0 when every job rendered, 1 when any failed; throws
// InputError when the file itself is unusable.
int runBatch(const BatchOptions& options);

}  // namespace explorer
