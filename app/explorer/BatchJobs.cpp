#include "BatchJobs.h"
#include "EvTable.h"
#include "UntrustedJson.h"

#include "medialoop/base/Errors.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <fstream>
#include <set>
#include <sstream>

namespace explorer {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Bounds on what one jobs file may ask for, checked before any job is built or rendered.
constexpr double kMaxBatchJobs = 100000, kMaxBatchPngs = 100000;

const std::set<std::string> kFields = {
    "name", "mesh", "layers", "camera", "yaw_deg", "pitch_deg", "zoom", "size", "turntable", "msaa",
    "transparent", "ui", "opacity", "clip", "overlay", "pick_vertex", "focus_vertex", "level",
    "display_level", "approx_level", "singular_rings", "eps", "evaluator", "criterion", "method",
    "compare_with", "side_by_side", "frame_pick", "balls", "readout", "legend", "balls_b",
    "ev_table", "ev_table_csv"};

struct BadField : std::runtime_error {
    using std::runtime_error::runtime_error;
};

std::string resolve(const std::string& baseDir, const std::string& p) {
    if (p.empty() || fs::path(p).is_absolute()) return p;
    return (fs::path(baseDir) / p).lexically_normal().string();
}

// A list field: a string, or an array of strings (or of objects, for cameras).
std::vector<json> alternatives(const json& e, const char* key) {
    if (!e.contains(key)) return {json()};
    const json& v = e.at(key);
    if (v.is_array()) {
        if (v.empty()) throw BadField(std::string("field '") + key + "' is an empty list");
        return std::vector<json>(v.begin(), v.end());
    }
    return {v};
}

int intField(const json& e, const char* key, int lo, int hi) {
    const json& v = e.at(key);
    if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi)
        throw BadField(std::string("field '") + key + "' must be an integer in [" + std::to_string(lo) + ", " +
                       std::to_string(hi) + "], got " + medialoop::cli::brief(v));
    return v.get<int>();
}

double numberField(const json& e, const char* key) {
    const json& v = e.at(key);
    if (!v.is_number()) throw BadField(std::string("field '") + key + "' must be a number, got " + medialoop::cli::brief(v));
    return v.get<double>();
}

bool boolField(const json& e, const char* key) {
    const json& v = e.at(key);
    if (!v.is_boolean()) throw BadField(std::string("field '") + key + "' must be true or false, got " + medialoop::cli::brief(v));
    return v.get<bool>();
}

std::string stringField(const json& v, const char* key) {
    if (!v.is_string()) throw BadField(std::string("field '") + key + "' must be a string, got " + medialoop::cli::brief(v));
    return v.get<std::string>();
}

std::string stem(const std::string& path) { return fs::path(path).stem().string(); }

std::string layerTag(std::string layers) {
    for (char& c : layers)
        if (c == ',') c = '+';
    return layers.empty() ? "first-look" : layers;
}

// The fields of E (one combination chosen) into JOB; throws BadField.
void readJob(const json& e, const std::string& baseDir, BatchJob& job) {
    for (auto it = e.begin(); it != e.end(); ++it)
        if (!kFields.count(it.key())) throw BadField("unknown field '" + it.key() + "'");
    if (e.contains("size")) {
        const std::string s = stringField(e.at("size"), "size");
        char x = 0;
        std::istringstream in(s);
        if (!(in >> job.width >> x >> job.height) || (x != 'x' && x != 'X') || job.width < 16 || job.height < 16 ||
            job.width > 8192 || job.height > 8192)
            throw BadField("field 'size' must be \"WIDTHxHEIGHT\" between 16 and 8192, got '" + s + "'");
        job.sizeGiven = true;
    }
    // Beyond these ranges a float camera renders a blank image.
    auto angle = [&](const char* key) {
        const double a = numberField(e, key);
        if (!(std::abs(a) <= 1e6)) throw BadField(std::string("field '") + key + "' must be within +-1e6 degrees");
        return float(a);
    };
    if (e.contains("yaw_deg")) job.yawDeg = angle("yaw_deg");
    if (e.contains("pitch_deg")) job.pitchDeg = angle("pitch_deg");
    if (e.contains("zoom")) {
        const double z = numberField(e, "zoom");
        if (!(z >= 1e-6 && z <= 1e6)) throw BadField("field 'zoom' must be in [1e-6, 1e6]");
        job.zoom = float(z);
    }
    if (e.contains("turntable")) job.turntable = intField(e, "turntable", 0, 3600);
    if (e.contains("msaa")) job.msaa = intField(e, "msaa", 0, 64);
    if (e.contains("transparent")) job.transparent = boolField(e, "transparent");
    if (e.contains("ui")) job.ui = boolField(e, "ui");
    if (e.contains("opacity")) {
        const json& o = e.at("opacity");
        if (!o.is_object()) throw BadField("field 'opacity' must be an object {\"layer\": F}");
        for (auto it = o.begin(); it != o.end(); ++it) {
            if (!it->is_number() || !(it->get<double>() > 0 && it->get<double>() <= 1))
                throw BadField("opacity of '" + it.key() + "' must be a number in (0, 1], got " + medialoop::cli::brief(*it));
            job.opacity.emplace_back(it.key(), it->get<float>());
        }
    }
    if (e.contains("clip")) job.clip = stringField(e.at("clip"), "clip");
    if (e.contains("overlay")) job.overlay = resolve(baseDir, stringField(e.at("overlay"), "overlay"));
    if (e.contains("pick_vertex")) job.pickVertex = intField(e, "pick_vertex", 0, 1 << 30);
    if (e.contains("focus_vertex")) job.focusVertex = intField(e, "focus_vertex", 0, 1 << 30);
    // Ranges of the pipeline parameters are the pipeline's (a bad one fails that job).
    if (e.contains("level")) job.level = intField(e, "level", 0, 1 << 20);
    if (e.contains("display_level")) job.displayLevel = intField(e, "display_level", 1, 64);
    if (e.contains("approx_level")) job.approxLevel = intField(e, "approx_level", 0, 1 << 20);
    if (e.contains("singular_rings")) job.singularRings = intField(e, "singular_rings", 0, 1 << 20);
    if (e.contains("eps")) job.eps = numberField(e, "eps");
    if (e.contains("evaluator")) job.evaluator = stringField(e.at("evaluator"), "evaluator");
    if (e.contains("criterion")) job.criterion = stringField(e.at("criterion"), "criterion");
    if (e.contains("method")) job.method = stringField(e.at("method"), "method");
    if (e.contains("compare_with")) job.compareWith = stringField(e.at("compare_with"), "compare_with");
    if (e.contains("side_by_side")) job.sideBySide = boolField(e, "side_by_side");
    if (e.contains("frame_pick")) job.framePick = boolField(e, "frame_pick");
    if (e.contains("balls")) job.balls = intField(e, "balls", 1, 1 << 20);
    if (e.contains("readout")) job.readout = boolField(e, "readout");
    if (e.contains("legend")) job.legend = boolField(e, "legend");
    if (e.contains("balls_b")) job.ballsB = intField(e, "balls_b", 1, 1 << 20);
    if (e.contains("ev_table")) {
        job.evTable = stringField(e.at("ev_table"), "ev_table");
        EvFilter f;
        EvSort o;
        try {
            parseEvTableSpec(job.evTable, f, o);
        } catch (const std::exception& x) {
            throw BadField(x.what());
        }
    }
    if (e.contains("ev_table_csv")) job.evTableCsv = boolField(e, "ev_table_csv");
}

}  // namespace

BatchFile parseBatchJobs(const std::string& text, const std::string& baseDir) {
    const json root = medialoop::cli::parseUntrustedJson(text, "jobs file");
    if (!root.is_object() || !root.contains("jobs") || !root.at("jobs").is_array())
        throw medialoop::InputError("jobs file needs an object with a \"jobs\" array");
    BatchFile file;
    if (root.contains("output_dir")) {
        if (!root.at("output_dir").is_string()) throw medialoop::InputError("\"output_dir\" must be a string");
        file.outputDir = resolve(baseDir, root.at("output_dir").get<std::string>());
    }
    json defaults = json::object();
    if (root.contains("defaults")) {
        if (!root.at("defaults").is_object()) throw medialoop::InputError("\"defaults\" must be an object");
        defaults = root.at("defaults");
    }
    for (auto it = root.begin(); it != root.end(); ++it)
        if (it.key() != "jobs" && it.key() != "output_dir" && it.key() != "defaults")
            throw medialoop::InputError("jobs file: unknown top-level field '" + it.key() + "'");
    int entry = 0;
    for (const json& raw : root.at("jobs")) {
        ++entry;
        BatchJob bad;
        bad.entry = entry;
        bad.name = "job " + std::to_string(entry);
        if (!raw.is_object()) {
            bad.error = "a job must be an object, got " + medialoop::cli::brief(raw);
            file.jobs.push_back(bad);
            continue;
        }
        json e = defaults;
        e.update(raw);  // the entry's own fields over the defaults
        if (e.contains("name") && e.at("name").is_string()) bad.name = e.at("name").get<std::string>();
        try {
            const std::vector<json> meshes = alternatives(e, "mesh"), layerSets = alternatives(e, "layers"),
                                    cameras = alternatives(e, "camera");
            if (meshes.front().is_null()) throw BadField("no \"mesh\"");
            // Counted before any job is built: 1000 x 1000 x 1000 alternatives must not be.
            const double combinations = double(meshes.size()) * double(layerSets.size()) * double(cameras.size());
            if (double(file.jobs.size()) + combinations > kMaxBatchJobs)
                throw medialoop::InputError("jobs file: entry " + std::to_string(entry) + " makes the batch " +
                                            medialoop::cli::brief(json(double(file.jobs.size()) + combinations)) +
                                            " jobs, more than " + std::to_string(long(kMaxBatchJobs)));
            std::vector<BatchJob> expanded;
            for (std::size_t mi = 0; mi < meshes.size(); ++mi)
                for (const json& layers : layerSets)
                    for (std::size_t ci = 0; ci < cameras.size(); ++ci) {
                        BatchJob job;
                        job.entry = entry;
                        json one = e;
                        one.erase("mesh");
                        one.erase("layers");
                        one.erase("camera");
                        readJob(one, baseDir, job);
                        job.mesh = resolve(baseDir, stringField(meshes[mi], "mesh"));
                        if (!layers.is_null()) job.layers = stringField(layers, "layers");
                        const json& cam = cameras[ci];
                        if (cam.is_string()) job.cameraFile = resolve(baseDir, cam.get<std::string>());
                        else if (cam.is_object()) job.cameraJson = cam.dump();
                        else if (!cam.is_null())
                            throw BadField("field 'camera' must be a file name or a camera object, got " + medialoop::cli::brief(cam));
                        // The name: the entry's, else the mesh's; a suffix per listed alternative.
                        std::string name = e.contains("name") ? stringField(e.at("name"), "name") : stem(job.mesh);
                        if (meshes.size() > 1 && e.contains("name")) name += "-" + stem(job.mesh);
                        if (layerSets.size() > 1) name += "-" + layerTag(job.layers);
                        if (cameras.size() > 1) name += "-cam" + std::to_string(ci + 1);
                        if (name.empty() || name.find('/') != std::string::npos)
                            throw BadField("field 'name' must be a file name without '/', got '" + name + "'");
                        job.name = name;
                        expanded.push_back(std::move(job));
                    }
            for (auto& j : expanded) file.jobs.push_back(std::move(j));
        } catch (const BadField& err) {
            bad.error = err.what();
            file.jobs.push_back(bad);
        } catch (const std::exception& err) {  // nlohmann type errors
            bad.error = err.what();
            file.jobs.push_back(bad);
        }
    }
    // Two jobs writing one PNG would leave only the last: refused before anything is rendered.
    std::map<std::string, int> writer;
    double frames = 0;
    for (const BatchJob& job : file.jobs) {
        if (!job.error.empty()) continue;
        frames += std::max(job.turntable, 1);
        if (frames > kMaxBatchPngs)
            throw medialoop::InputError("jobs file: the batch would write more than " + std::to_string(long(kMaxBatchPngs)) + " PNGs");
        for (int f = 0; f < std::max(job.turntable, 1); ++f) {
            const std::string png = batchPngName(job, job.turntable > 0 ? f : -1);
            const auto [it, isNew] = writer.emplace(png, job.entry);
            if (!isNew)
                throw medialoop::InputError("jobs file: entries " + std::to_string(it->second) + " and " + std::to_string(job.entry) +
                                            " both write " + medialoop::cli::brief(json(png)) + ": give them distinct \"name\"s");
        }
    }
    return file;
}

BatchFile loadBatchJobs(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw medialoop::InputError("cannot open jobs file '" + path + "'");
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string dir = fs::absolute(path).parent_path().string();
    return parseBatchJobs(ss.str(), dir);
}

std::string batchPngName(const BatchJob& job, int frame) {
    if (frame < 0) return job.name + ".png";
    char n[16];
    std::snprintf(n, sizeof n, "-%03d", frame);
    return job.name + n + ".png";
}

std::string batchCsvName(const BatchJob& job) { return job.name + ".csv"; }

}  // namespace explorer
