#pragma once
// The job list of `medialoop-explorer --headless --batch jobs.json` (format in README.md):
// parsed and checked here without a GL context, so that a bad entry is one message and the
// others still render. An entry whose "mesh", "layers" or "camera" is an array stands for
// every combination (meshes x layer sets x cameras), one job each.
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace explorer {

struct BatchJob {
    int entry = 0;     // 1-based position in "jobs", for messages
    std::string name;  // PNG <name>.png in the output folder (turntable: <name>-NNN.png)
    std::string mesh;  // absolute or relative to the jobs file's folder, resolved
    std::string layers;  // a --layers list; empty: the first look
    std::string cameraFile;  // a camera JSON file (resolved), or
    std::string cameraJson;  // an inline camera object, dumped; both empty: framed
    std::optional<float> yawDeg, pitchDeg;  // after the camera: orbit to these angles
    float zoom = 1.0f;  // camera distance divided by this
    int width = 1280, height = 800;
    bool sizeGiven = false;  // else the command line's --size
    int turntable = 0;  // > 0: this many frames around the z axis, 360/N degrees apart
    // Unset: the command line's --msaa / --transparent.
    std::optional<int> msaa;  // samples of the multisampled framebuffer, 0: none
    std::optional<bool> transparent;
    bool ui = false;    // the panel in the picture
    std::vector<std::pair<std::string, float>> opacity;  // layer -> opacity in (0, 1]
    std::optional<std::string> clip;  // --clip AZIMUTH,ELEVATION,OFFSET
    std::string overlay;              // the overlay layer's file (resolved)
    int pickVertex = -1, focusVertex = -1;
    // Pipeline parameters over the command line's.
    std::optional<int> level, displayLevel, approxLevel, singularRings;
    std::optional<double> eps;
    std::optional<std::string> evaluator, criterion, method;
    std::optional<std::string> compareWith;  // --compare-with (ComparisonSpec.h)
    bool sideBySide = false, framePick = false;
    int balls = 0;         // the balls layer's count (--balls), 0: its default
    bool readout = false;  // --readout
    bool legend = false;   // --legend: the layers' legends in the picture
    int ballsB = 0;        // --balls-b: side by side, B's ball count (0: as A's)
    std::string evTable;   // --ev-table: the EV panel's filter and sort (EvTable.h), checked here
    bool evTableCsv = false;  // also write that table as <name>.csv (--ev-table-csv)
    std::string error;  // non-empty: the entry is bad; reported and skipped
};

struct BatchFile {
    std::vector<BatchJob> jobs;
    std::string outputDir;  // "output_dir" resolved against the file's folder; empty: none given
};

// TEXT is the jobs file's content, BASE_DIR its folder (relative paths in it are relative to
// that). Throws medialoop::InputError when TEXT is not JSON or has no "jobs" array; a bad
// entry only sets that job's error.
BatchFile parseBatchJobs(const std::string& text, const std::string& baseDir);
BatchFile loadBatchJobs(const std::string& path);  // throws InputError if unreadable

// Output PNG of frame FRAME of JOB (FRAME < 0: no turntable).
std::string batchPngName(const BatchJob& job, int frame);
// Output CSV of JOB's EV table ("ev_table_csv": true): <name>.csv.
std::string batchCsvName(const BatchJob& job);

}  // namespace explorer
