// The --batch job list (BatchJobs.h): lists expand into every combination with names from
// the varying part, defaults apply under the entries' own fields, paths are relative to the
// file's folder, and a bad entry is one error while the others stay.
#include "BatchJobs.h"

#include "medialoop/base/Errors.h"

#include <gtest/gtest.h>

using namespace explorer;

namespace {

TEST(BatchJobs, ListsExpandIntoEveryCombination) {
    const BatchFile f = parseBatchJobs(R"({"output_dir": "pics", "defaults": {"size": "320x200", "msaa": 4},
        "jobs": [{"name": "fig", "mesh": ["a.off", "/abs/b.obj"], "layers": ["surface,ma-inner", "lfs"],
                  "camera": ["c1.json", {"target": [0, 0, 0], "distance": 3, "yaw": 0, "pitch": 0}],
                  "msaa": 0, "turntable": 3}]})",
                                       "/base");
    EXPECT_EQ(f.outputDir, "/base/pics");
    ASSERT_EQ(f.jobs.size(), 8u);
    EXPECT_EQ(f.jobs[0].name, "fig-a-surface+ma-inner-cam1");
    EXPECT_EQ(f.jobs[0].mesh, "/base/a.off");
    EXPECT_EQ(f.jobs[0].cameraFile, "/base/c1.json");
    EXPECT_FALSE(f.jobs[1].cameraJson.empty());
    EXPECT_EQ(f.jobs[7].name, "fig-b-lfs-cam2");
    EXPECT_EQ(f.jobs[7].mesh, "/abs/b.obj");
    for (const BatchJob& j : f.jobs) {
        EXPECT_TRUE(j.error.empty()) << j.error;
        EXPECT_EQ(j.width, 320);
        EXPECT_EQ(j.msaa.value_or(-1), 0) << "the entry's own field over the default";
        EXPECT_EQ(j.turntable, 3);
        EXPECT_EQ(j.entry, 1);
    }
    EXPECT_EQ(batchPngName(f.jobs[0], 2), "fig-a-surface+ma-inner-cam1-002.png");
    EXPECT_EQ(batchPngName(f.jobs[0], -1), "fig-a-surface+ma-inner-cam1.png");
}

TEST(BatchJobs, ABadEntryIsOneErrorAndTheOthersStay) {
    const BatchFile f = parseBatchJobs(R"({"jobs": [
        {"mesh": "good.off"},
        {"mesh": "x.off", "colour": "red"},
        {"mesh": "x.off", "size": "big"},
        {"mesh": "x.off", "turntable": -1},
        {"layers": "surface"},
        {"mesh": "x.off", "opacity": {"surface": 2}},
        7]})",
                                       "/d");
    ASSERT_EQ(f.jobs.size(), 7u);
    EXPECT_TRUE(f.jobs[0].error.empty());
    EXPECT_EQ(f.jobs[0].name, "good");
    EXPECT_EQ(f.jobs[1].error, "unknown field 'colour'");
    EXPECT_NE(f.jobs[2].error.find("field 'size'"), std::string::npos);
    EXPECT_NE(f.jobs[3].error.find("field 'turntable'"), std::string::npos);
    EXPECT_EQ(f.jobs[4].error, "no \"mesh\"");
    EXPECT_NE(f.jobs[5].error.find("opacity of 'surface'"), std::string::npos);
    EXPECT_NE(f.jobs[6].error.find("must be an object"), std::string::npos);
    EXPECT_EQ(f.jobs[6].entry, 7);
}

TEST(BatchJobs, SideBySideFields) {
    const BatchFile f = parseBatchJobs(R"({"jobs": [
        {"mesh": "a.off", "compare_with": "level=8", "side_by_side": true, "frame_pick": true, "pick_vertex": 3,
         "balls": 200, "readout": true},
        {"mesh": "a.off", "side_by_side": "yes"},
        {"mesh": "a.off", "compare_with": 8}]})",
                                       "/d");
    ASSERT_EQ(f.jobs.size(), 3u);
    EXPECT_TRUE(f.jobs[0].error.empty()) << f.jobs[0].error;
    EXPECT_EQ(f.jobs[0].compareWith.value_or(""), "level=8");
    EXPECT_TRUE(f.jobs[0].sideBySide);
    EXPECT_TRUE(f.jobs[0].framePick);
    EXPECT_EQ(f.jobs[0].balls, 200);
    EXPECT_TRUE(f.jobs[0].readout);
    EXPECT_NE(f.jobs[1].error.find("side_by_side"), std::string::npos) << f.jobs[1].error;
    EXPECT_NE(f.jobs[2].error.find("compare_with"), std::string::npos) << f.jobs[2].error;
}

TEST(BatchJobs, AFileThatIsNoJobListThrows) {
    EXPECT_THROW(parseBatchJobs("{", "/"), medialoop::InputError);
    EXPECT_THROW(parseBatchJobs("{\"jobs\": 3}", "/"), medialoop::InputError);
    EXPECT_THROW(parseBatchJobs("{\"jobs\": [], \"extra\": 1}", "/"), medialoop::InputError);
}

// Issue 22: 200,000 nested arrays (400 KB) overflowed the stack in nlohmann's dump() while
// the error message was built; a camera object nested as deep inside a job too.
TEST(BatchJobs, DeeplyNestedJsonIsOneErrorNotAStackOverflow) {
    const std::string deep = std::string(200000, '[') + std::string(200000, ']');
    try {
        parseBatchJobs(deep, "/");
        ADD_FAILURE() << "accepted";
    } catch (const medialoop::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("nests deeper than"), std::string::npos) << e.what();
    }
    const std::string inCamera = "{\"jobs\": [{\"name\": \"a\", \"camera\": {\"target\": " + deep + "}}]}";
    EXPECT_THROW(parseBatchJobs(inCamera, "/"), medialoop::InputError);
    // Not deep, but long: the message quotes at most 60 characters of the value.
    const BatchFile f = parseBatchJobs("{\"jobs\": [{\"name\": \"b\", \"eps\": \"" + std::string(100000, 'x') + "\"}]}", "/");
    ASSERT_EQ(f.jobs.size(), 1u);
    EXPECT_LT(f.jobs[0].error.size(), 200u) << f.jobs[0].error.substr(0, 300);
    // Zoom and angles out of a float camera's range are refused, not rendered blank.
    for (const char* bad : {"\"zoom\": 1e-30", "\"zoom\": 1e39", "\"yaw_deg\": 1e39"}) {
        const BatchFile g = parseBatchJobs(std::string("{\"jobs\": [{\"name\": \"c\", ") + bad + "}]}", "/");
        ASSERT_EQ(g.jobs.size(), 1u);
        EXPECT_FALSE(g.jobs[0].error.empty()) << bad;
    }
}

// Issue 22: two jobs with one output name overwrote each other ("2 PNGs", one file), also
// jobs named from defaults only; a list of 1000 x 1000 x 1000 alternatives was built in full.
TEST(BatchJobs, TwoJobsWritingOnePngAreRefusedBeforeAnyRender) {
    for (const char* jobs : {R"([{"name": "a", "mesh": "m.off"}, {"name": "a", "mesh": "n.off"}])",
                             R"([{"mesh": "m.off"}, {"mesh": "m.off", "eps": 0.5}])",
                             R"([{"name": "t", "mesh": "m.off", "turntable": 3}, {"name": "t-001", "mesh": "m.off"}])"}) {
        try {
            parseBatchJobs(std::string("{\"jobs\": ") + jobs + "}", "/");
            ADD_FAILURE() << "accepted " << jobs;
        } catch (const medialoop::InputError& e) {
            EXPECT_NE(std::string(e.what()).find("both write"), std::string::npos) << e.what();
        }
    }
    EXPECT_NO_THROW(parseBatchJobs(R"({"jobs": [{"name": "a", "mesh": "m.off"}, {"name": "b", "mesh": "m.off"}]})", "/"));
    std::string thousand = "[";
    for (int i = 0; i < 1000; ++i) thousand += (i ? ",\"m" : "\"m") + std::to_string(i) + ".off\"";
    thousand += "]";
    std::string cameras = "[";
    for (int i = 0; i < 1000; ++i) cameras += i ? ",{}" : "{}";
    cameras += "]";
    const BatchFile f =
        parseBatchJobs("{\"jobs\": [{\"name\": \"x\", \"mesh\": " + thousand + ", \"camera\": " + cameras + "}]}", "/");
    ASSERT_EQ(f.jobs.size(), 1u) << "the 1e6 combinations were built";
    EXPECT_NE(f.jobs[0].error.find("more than 100000"), std::string::npos) << f.jobs[0].error;
}

TEST(BatchJobs, EvTableFilterAndCsv) {
    const BatchFile f = parseBatchJobs(R"({"jobs": [
        {"mesh": "a.off", "name": "j1", "ev_table": "valence=8,sort=in-desc", "ev_table_csv": true},
        {"mesh": "a.off", "name": "j2", "ev_table": "valence=eight"},
        {"mesh": "a.off", "name": "j3", "ev_table_csv": "yes"}]})",
                                       "/d");
    ASSERT_EQ(f.jobs.size(), 3u);
    EXPECT_TRUE(f.jobs[0].error.empty()) << f.jobs[0].error;
    EXPECT_EQ(f.jobs[0].evTable, "valence=8,sort=in-desc");
    EXPECT_TRUE(f.jobs[0].evTableCsv);
    EXPECT_EQ(batchCsvName(f.jobs[0]), "j1.csv");
    EXPECT_NE(f.jobs[1].error.find("eight"), std::string::npos) << "checked when the file is read: " << f.jobs[1].error;
    EXPECT_NE(f.jobs[2].error.find("ev_table_csv"), std::string::npos) << f.jobs[2].error;
}

}  // namespace

// Issue 23: legends in the picture and B's own ball count, optional per job.
TEST(BatchJobs, LegendAndBallsOfRunB) {
    const BatchFile f = parseBatchJobs(R"({"defaults": {"legend": true}, "jobs": [
        {"mesh": "a.off", "name": "j1", "side_by_side": true, "balls": 3, "balls_b": 300},
        {"mesh": "a.off", "name": "j2", "legend": false},
        {"mesh": "a.off", "name": "j3", "legend": "yes"},
        {"mesh": "a.off", "name": "j4", "balls_b": 0}]})",
                                       "/d");
    ASSERT_EQ(f.jobs.size(), 4u);
    EXPECT_TRUE(f.jobs[0].error.empty()) << f.jobs[0].error;
    EXPECT_TRUE(f.jobs[0].legend) << "from the defaults";
    EXPECT_EQ(f.jobs[0].balls, 3);
    EXPECT_EQ(f.jobs[0].ballsB, 300);
    EXPECT_FALSE(f.jobs[1].legend);
    EXPECT_NE(f.jobs[2].error.find("legend"), std::string::npos) << f.jobs[2].error;
    EXPECT_NE(f.jobs[3].error.find("balls_b"), std::string::npos) << f.jobs[3].error;
}
