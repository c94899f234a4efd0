// Screenshot regression tests: medialoop-explorer --headless renders fixed scenes through
// OSMesa; each image is compared with screenshots/<name>.png.
//
// Metric: a pixel differs when any channel differs by more than kChannelTolerance (8/255);
// a test fails when more than kMaxDifferingFraction (1%) of the pixels differ, or when the
// sizes differ. On failure <out>/<name>.png (the render) and <out>/<name>-diff.png
// (differing pixels red over a faded reference) are kept. Both the render and the
// reference must pass content checks: enough non-background pixels and the colours the
// layer must show.
//
// MEDIALOOP_UPDATE_SCREENSHOTS=1 rewrites the references instead of comparing
// (cmake --build build --target update-screenshots, or scripts/update-screenshots.sh).
#include "medialoop/mesh/MeshIO.h"
#include "medialoop/mesh/ShapeGenerators.h"
#include "medialoop/surface/LimitSurface.h"
#include "medialoop/surface/Tessellation.h"

#include <gtest/gtest.h>
#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

namespace fs = std::filesystem;
using namespace medialoop;

namespace {

constexpr int kChannelTolerance = 8;
constexpr double kMaxDifferingFraction = 0.01;
constexpr int kWidth = 640, kHeight = 480;

struct Image {
    int w = 0, h = 0;
    std::vector<unsigned char> rgb;  // 3 bytes per pixel
    const unsigned char* at(int i) const { return rgb.data() + 3 * std::size_t(i); }
    int pixels() const { return w * h; }
};

bool loadPng(const std::string& path, Image& img) {
    int n = 0;
    unsigned char* d = stbi_load(path.c_str(), &img.w, &img.h, &n, 3);
    if (!d) return false;
    img.rgb.assign(d, d + std::size_t(img.w) * std::size_t(img.h) * 3);
    stbi_image_free(d);
    return true;
}

bool updating() {
    const char* e = std::getenv("MEDIALOOP_UPDATE_SCREENSHOTS");
    return e && *e && std::string(e) != "0";
}

// Hue in degrees [0, 360), saturation and value in [0, 1].
void hsv(const unsigned char* p, float& h, float& s, float& v) {
    const float r = p[0] / 255.0f, g = p[1] / 255.0f, b = p[2] / 255.0f;
    const float mx = std::max({r, g, b}), mn = std::min({r, g, b}), d = mx - mn;
    v = mx;
    s = mx > 0 ? d / mx : 0;
    if (d <= 1e-6f) {
        h = 0;
        return;
    }
    if (mx == r)
        h = 60.0f * std::fmod((g - b) / d, 6.0f);
    else if (mx == g)
        h = 60.0f * ((b - r) / d + 2.0f);
    else
        h = 60.0f * ((r - g) / d + 4.0f);
    if (h < 0) h += 360.0f;
}

double backgroundFraction(const Image& img) {
    long n = 0;
    for (int i = 0; i < img.pixels(); ++i) {
        const unsigned char* p = img.at(i);
        if (p[0] >= 250 && p[1] >= 250 && p[2] >= 250) ++n;
    }
    return double(n) / img.pixels();
}

// Fraction of pixels with hue in [h0, h1] (wrapping), saturation >= sMin, value >= vMin.
double hueFraction(const Image& img, float h0, float h1, float sMin = 0.35f, float vMin = 0.15f) {
    long n = 0;
    for (int i = 0; i < img.pixels(); ++i) {
        float h, s, v;
        hsv(img.at(i), h, s, v);
        if (s < sMin || v < vMin) continue;
        const bool in = h0 <= h1 ? (h >= h0 && h <= h1) : (h >= h0 || h <= h1);
        if (in) ++n;
    }
    return double(n) / img.pixels();
}

// Number of 30-degree hue bins holding at least MIN_FRACTION of the image (saturated pixels).
int hueBins(const Image& img, double minFraction, float sMin = 0.35f) {
    std::vector<long> bins(12, 0);
    for (int i = 0; i < img.pixels(); ++i) {
        float h, s, v;
        hsv(img.at(i), h, s, v);
        if (s >= sMin && v >= 0.15f) ++bins[std::size_t(int(h / 30.0f) % 12)];
    }
    int n = 0;
    for (long b : bins)
        if (double(b) / img.pixels() >= minFraction) ++n;
    return n;
}

class ExplorerScreenshots : public ::testing::Test {
protected:
    static fs::path out() { return fs::path(SCREENSHOT_OUT_DIR); }

    static void SetUpTestSuite() {
        fs::create_directories(out());
        writeObj((out() / "cuboid.obj").string(), makeCuboid(2, 1, 1));
        writeObj((out() / "cross.obj").string(), makeCrossPrism(0.5, 0.8));
        writeObj((out() / "bipyramid8.obj").string(), bipyramid8());
        writeObj((out() / "torus.obj").string(), makeTorus(3, 1, 24, 12));
        // A mesh file for the overlay: the cuboid's limit surface as a coarse uniform
        // tessellation (what `medialoop tessellate --level 3` writes), 108 triangles.
        writeObj((out() / "cuboid-level3.obj").string(), tessellate(LimitSurface(makeCuboid(2, 1, 1)), 3).mesh());
        // A fixed camera per scene, so the references do not depend on framing code.
        writeCamera("cam-cuboid.json", "[0, 0, 0]", 4.6, 0.7, 0.45);
        writeCamera("cam-cuboid-close.json", "[0, 0, 0]", 2.9, 0.7, 0.45);
        writeCamera("cam-cross.json", "[0, 0, 0]", 8.5, 0.45, 0.95);
        writeCamera("cam-cross-close.json", "[0, 0, 0]", 5.5, 0.45, 0.95);
        writeCamera("cam-bipyramid.json", "[0, 0, 0]", 2.6, 0.7, 0.35);
        writeCamera("cam-bipyramid-far.json", "[0, 0, 0]", 3.4, 0.7, 0.35);
        writeCamera("cam-torus.json", "[0, 0, 0]", 13.0, 0.7, 0.75);
    }

    static void writeCamera(const std::string& name, const std::string& target, double dist, double yaw,
                            double pitch) {
        std::ofstream f(out() / name);
        f << "{\"target\": " << target << ", \"distance\": " << dist << ", \"yaw\": " << yaw
          << ", \"pitch\": " << pitch << ", \"fov_deg\": 35, \"scene_radius\": 2.0}\n";
    }

    // Eight equator vertices (valence 4, bounded curvature) and two apexes of valence 8
    // (singular), with a fixed jitter so that no symmetry hides the cos 2theta mode: the
    // spike inspector's scenes.
    static TriMesh bipyramid8() {
        const int n = 8;
        auto jitter = [](int i, int k) { return 0.1 * std::sin(12.9898 * i + 78.233 * k); };
        TriMesh m;
        for (int i = 0; i < n; ++i) {
            const double a = 2 * M_PI * i / n;
            m.points.emplace_back(std::cos(a) + jitter(i, 0), std::sin(a) + jitter(i, 1), jitter(i, 2));
        }
        m.points.emplace_back(jitter(n, 0), jitter(n, 1), 1.0 + jitter(n, 2));
        m.points.emplace_back(jitter(n + 1, 0), jitter(n + 1, 1), -1.0 + jitter(n + 1, 2));
        for (int i = 0; i < n; ++i) {
            const int j = (i + 1) % n;
            m.faces.push_back({i, j, n});
            m.faces.push_back({j, i, n + 1});
        }
        return m;
    }

    // Renders NAME with ARGS (run in the output folder, so paths in the panel are short).
    Image render(const std::string& name, const std::string& args, int w = kWidth, int h = kHeight) {
        const fs::path png = out() / (name + ".png");
        fs::remove(png);
        const std::string cmd = "cd '" + out().string() + "' && '" + std::string(EXPLORER_BIN) +
                                "' --headless --no-cache --size " + std::to_string(w) + "x" +
                                std::to_string(h) + " --screenshot '" + png.string() + "' " + args +
                                " > '" + name + ".log' 2>&1";
        const int rc = std::system(cmd.c_str());
        Image img;
        EXPECT_EQ(rc, 0) << cmd << "\n(see " << (out() / (name + ".log")).string() << ")";
        EXPECT_TRUE(loadPng(png.string(), img)) << "no image " << png;
        return img;
    }

    // Compares IMG with the reference (or replaces it when updating); CHECK runs the
    // content checks on both.
    template <class Check>
    void compare(const std::string& name, const Image& img, Check check) {
        ASSERT_GT(img.pixels(), 0);
        {
            SCOPED_TRACE("render " + name);
            check(img);
        }
        const fs::path ref = fs::path(SCREENSHOT_DIR) / (name + ".png");
        if (updating()) {
            ASSERT_FALSE(::testing::Test::HasFailure()) << "not updating " << ref << ": the render fails its checks";
            fs::create_directories(ref.parent_path());
            fs::copy_file(out() / (name + ".png"), ref, fs::copy_options::overwrite_existing);
            std::printf("updated %s\n", ref.string().c_str());
            return;
        }
        Image r;
        ASSERT_TRUE(loadPng(ref.string(), r))
            << "missing reference " << ref << " (cmake --build <build> --target update-screenshots)";
        {
            SCOPED_TRACE("reference " + name);
            check(r);
        }
        ASSERT_EQ(r.w, img.w);
        ASSERT_EQ(r.h, img.h);
        long differing = 0;
        std::vector<unsigned char> diff(r.rgb.size());
        for (int i = 0; i < img.pixels(); ++i) {
            const unsigned char *a = img.at(i), *b = r.at(i);
            int d = 0;
            for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a[c]) - int(b[c])));
            unsigned char* o = diff.data() + 3 * std::size_t(i);
            if (d > kChannelTolerance) {
                ++differing;
                o[0] = 255, o[1] = 0, o[2] = 0;
            } else {
                for (int c = 0; c < 3; ++c) o[c] = (unsigned char)(160 + b[c] * 95 / 255);
            }
        }
        const double fraction = double(differing) / img.pixels();
        if (fraction > kMaxDifferingFraction) {
            const fs::path d = out() / (name + "-diff.png");
            stbi_write_png(d.string().c_str(), img.w, img.h, 3, diff.data(), img.w * 3);
            ADD_FAILURE() << name << ": " << fraction * 100 << "% of pixels differ by more than " << kChannelTolerance
                          << "/255 (limit " << kMaxDifferingFraction * 100 << "%); render "
                          << (out() / (name + ".png")) << ", diff " << d;
        }
    }
};

TEST_F(ExplorerScreenshots, LimitSurfacePatchColours) {
    const Image img = render("surface-patches",
                             "--mesh cuboid.obj --camera cam-cuboid.json --layers patches,control,extraordinary");
    compare("surface-patches", img, [](const Image& im) {
        EXPECT_GT(1.0 - backgroundFraction(im), 0.08);
        EXPECT_GE(hueBins(im, 0.004), 5) << "patch colours: expected many distinct hues";
        EXPECT_GT(hueFraction(im, 20, 40, 0.7f, 0.6f), 0.0003) << "orange extraordinary-vertex markers";
    });
}

// The first look, no --layers (issue 14: both MA layers were off and the surface opaque, so a
// new user saw a grey blob): the inner MA in red through the translucent limit surface.
TEST_F(ExplorerScreenshots, FirstLookShowsTheInnerMedialAxisThroughTheSurface) {
    const Image img = render("first-look", "--mesh cuboid.obj --camera cam-cuboid-close.json");
    compare("first-look", img, [](const Image& im) {
        EXPECT_GT(1.0 - backgroundFraction(im), 0.10) << "the surface";
        EXPECT_GT(hueFraction(im, 350, 15, 0.3f), 0.02) << "the inner-MA red, seen through the surface";
        // The translucent surface over a white background: light grey-blue, unsaturated.
        long grey = 0;
        for (int i = 0; i < im.pixels(); ++i) {
            float h, s, v;
            hsv(im.at(i), h, s, v);
            if (s < 0.15f && v > 0.6f && v < 0.97f) ++grey;
        }
        EXPECT_GT(double(grey) / im.pixels(), 0.03) << "the translucent surface around the MA";
    });
}

// --layers keeps its meaning: a listed surface is opaque (the registry's listed opacity), so
// the inner MA inside it is hidden, as before the first look changed the defaults.
TEST_F(ExplorerScreenshots, ListedLayersAreOpaqueAsBefore) {
    const Image img = render("listed-opaque", "--mesh cuboid.obj --camera cam-cuboid-close.json --layers surface,ma-inner");
    EXPECT_GT(1.0 - backgroundFraction(img), 0.10);
    EXPECT_LT(hueFraction(img, 350, 15, 0.3f), 0.001) << "the MA shows through a surface named in --layers";
}

TEST_F(ExplorerScreenshots, InnerMedialAxis) {
    const Image img = render("ma-inner", "--mesh cuboid.obj --camera cam-cuboid.json --layers ma-inner,control");
    compare("ma-inner", img, [](const Image& im) {
        EXPECT_GT(1.0 - backgroundFraction(im), 0.03);
        EXPECT_GT(hueFraction(im, 350, 15), 0.02) << "the inner-MA red";
    });
}

// --method: the MA layers show a baseline's soups. Power crust's complex of the Voronoi poles
// (medial/PowerShape.h) on the cuboid is red like the smooth inner MA but another soup, so the
// picture differs from the smooth method's reference in the same view; a bad name is one line.
TEST_F(ExplorerScreenshots, BaselineInnerMedialAxisFromTheMethodOption) {
    const Image img = render("ma-inner-power-shape",
                             "--mesh cuboid.obj --camera cam-cuboid.json --layers ma-inner,control --method power-shape");
    ASSERT_GT(img.pixels(), 0);
    // The complex of the poles is a compact body around the cuboid's centre (2.2 % of the
    // picture, 1.3 % red when this test was written), smaller than the smooth MA's sheets.
    EXPECT_GT(1.0 - backgroundFraction(img), 0.015);
    EXPECT_GT(hueFraction(img, 350, 15), 0.008) << "the inner-MA red";
    Image smooth;
    ASSERT_TRUE(loadPng(std::string(SCREENSHOT_DIR) + "/ma-inner.png", smooth));
    ASSERT_EQ(smooth.pixels(), img.pixels());
    long differing = 0;
    for (int i = 0; i < img.pixels(); ++i)
        for (int c = 0; c < 3; ++c)
            if (std::abs(int(img.at(i)[c]) - int(smooth.at(i)[c])) > kChannelTolerance) {
                ++differing;
                break;
            }
    EXPECT_GT(double(differing) / img.pixels(), 0.01) << "the power shape looks like the smooth method's soup";

    const fs::path log = out() / "bad-method.log";
    const std::string cmd = "cd '" + out().string() + "' && '" + std::string(EXPLORER_BIN) +
                            "' --headless --mesh cuboid.obj --method nope --screenshot '" +
                            (out() / "bad-method.png").string() + "' > '" + log.string() + "' 2>&1";
    const int rc = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(rc));
    EXPECT_EQ(WEXITSTATUS(rc), 2);
    std::ifstream f(log);
    const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text.rfind("medialoop-explorer: error: ", 0), 0u) << text;
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
}

TEST_F(ExplorerScreenshots, OuterMedialAxis) {
    const Image img = render("ma-outer", "--mesh cross.obj --camera cam-cross.json --layers ma-outer,surface "
                                         "--opacity surface=0.5");
    compare("ma-outer", img, [](const Image& im) {
        EXPECT_GT(1.0 - backgroundFraction(im), 0.10);
        EXPECT_GT(hueFraction(im, 205, 235), 0.03) << "the outer-MA blue";
    });
}

TEST_F(ExplorerScreenshots, LfsColourMap) {
    const Image img = render("lfs", "--mesh cuboid.obj --camera cam-cuboid-close.json --layers lfs");
    compare("lfs", img, [](const Image& im) {
        EXPECT_GT(1.0 - backgroundFraction(im), 0.15);
        // viridis spans blue-violet, teal, green and yellow
        EXPECT_GE(hueBins(im, 0.003), 3) << "several viridis colours";
        EXPECT_GT(hueFraction(im, 45, 75), 0.002) << "viridis yellow (high lfs)";
        EXPECT_GT(hueFraction(im, 160, 260), 0.002) << "viridis teal/blue (low lfs)";
    });
}

TEST_F(ExplorerScreenshots, EpsSamplingDepth) {
    const Image img = render("eps-depth", "--mesh cuboid.obj --camera cam-cuboid-close.json --layers eps --eps 0.3");
    compare("eps-depth", img, [](const Image& im) {
        EXPECT_GT(1.0 - backgroundFraction(im), 0.15);
        EXPECT_GE(hueBins(im, 0.003, 0.3f), 2) << "depth colours";
    });
}

// The eps mesh over the opaque limit surface (hand480, its default view): the sampled mesh's
// triangles coincide with the surface at their corners and z-fought with it in grey speckles
// (2.1% of the shape's pixels before); the limit surface's larger polygon offset (pushed
// back, SurfaceLayer) makes the eps mesh win.
TEST_F(ExplorerScreenshots, EpsMeshOverTheSurfaceDoesNotZFight) {
    const std::string hand = (fs::path(SCREENSHOT_DIR).parent_path() / "assets" / "hand480.off").string();
    const Image img = render("eps-over-surface", "--mesh '" + hand + "' --layers surface,eps --eps 0.25", 900, 700);
    compare("eps-over-surface", img, [](const Image& im) {
        long shape = 0, grey = 0;
        for (int i = 0; i < im.pixels(); ++i) {
            const unsigned char* p = im.at(i);
            if (p[0] >= 250 && p[1] >= 250 && p[2] >= 250) continue;
            ++shape;
            float h, s, v;
            hsv(p, h, s, v);
            if (s < 0.15f && v > 0.6f && v < 0.97f) ++grey;  // the surface's light grey
        }
        ASSERT_GT(shape, im.pixels() / 10);
        EXPECT_LT(double(grey) / double(shape), 0.005) << "the grey surface shows through the eps mesh";
    });
}

TEST_F(ExplorerScreenshots, MedialSphereAtFootPoint) {
    const Image img = render("sphere", "--mesh cuboid.obj --camera cam-cuboid-close.json --layers surface,spheres "
                                       "--opacity surface=0.3 --pick-vertex 20");
    compare("sphere", img, [](const Image& im) {
        EXPECT_GT(1.0 - backgroundFraction(im), 0.15);
        EXPECT_GT(hueFraction(im, 340, 20, 0.25f), 0.01) << "the inner sphere";
        EXPECT_GT(hueFraction(im, 50, 70, 0.6f, 0.8f), 0.00005) << "the yellow foot point";
    });
}

TEST_F(ExplorerScreenshots, UiPanel) {
    const Image img = render("ui", "--mesh cuboid.obj --camera cam-cuboid.json --layers patches,control "
                                   "--ui --no-timings --assets-dir . --pick-vertex 20",
                             1024, 640);
    compare("ui", img, [](const Image& im) {
        // The panel: dark pixels down the left side, the ImGui progress-bar yellow.
        long dark = 0, total = 0;
        for (int y = 20; y < im.h - 20; ++y)
            for (int x = 12; x < 340; ++x) {
                const unsigned char* p = im.at(y * im.w + x);
                ++total;
                if (p[0] < 90 && p[1] < 90 && p[2] < 110) ++dark;
            }
        EXPECT_GT(double(dark) / double(total), 0.4) << "the panel background";
        EXPECT_GT(hueFraction(im, 40, 50, 0.8f, 0.7f), 0.002) << "progress bars";
        EXPECT_GE(hueBins(im, 0.003), 4) << "the patch-coloured surface";
    });
}

// The whole panel (a tall window) with a pick and a mesh in a deeply nested folder: the path
// is shortened in the middle (full text in a tooltip), the pick readout (foot vertex, its
// patch and (u, v), the spheres) wraps within the panel instead of running off its edge.
TEST_F(ExplorerScreenshots, UiPanelWrapsLongTexts) {
    const fs::path deep = out() / "a-rather-long-folder-name-for-meshes" / "and-another-level-below-it";
    fs::create_directories(deep);
    fs::copy_file(out() / "cuboid.obj", deep / "cuboid-with-a-long-file-name.obj", fs::copy_options::overwrite_existing);
    const Image img = render("ui-long-texts",
                             "--mesh '" + (deep / "cuboid-with-a-long-file-name.obj").string() +
                                 "' --camera cam-cuboid.json --layers surface,spheres --opacity surface=0.4 "
                                 "--ui --no-timings --assets-dir . --pick-vertex 20",
                             1024, 1200);
    compare("ui-long-texts", img, [](const Image& im) {
        // Nothing is drawn between the panel's right edge and the scene: text cut off at the
        // edge used to run under the window border. (Panel: x < 358; the scene starts at 366.)
        long stray = 0;
        for (int y = 20; y < im.h - 20; ++y)
            for (int x = 359; x < 364; ++x) {
                const unsigned char* p = im.at(y * im.w + x);
                if (p[0] < 200) ++stray;
            }
        EXPECT_EQ(stray, 0) << "panel content beyond the panel";
        EXPECT_GT(hueFraction(im, 340, 20, 0.25f), 0.005) << "the picked inner sphere";
    });
}

// The spike inspector (issue 9): the EV panel with both evaluators' radii at every EV (the
// comparison run), the Gregory-cap outlines around the EVs.
TEST_F(ExplorerScreenshots, ExtraordinaryVertexPanel) {
    const Image img = render("ev-panel", "--mesh bipyramid8.obj --camera cam-bipyramid-far.json --approx-level 3 "
                                         "--layers surface,ev-panel,gregory --compare --ui --no-timings --assets-dir .",
                             1024, 640);
    compare("ev-panel", img, [](const Image& im) {
        EXPECT_GT(hueFraction(im, 290, 310, 0.6f, 0.6f), 0.0004) << "singular radii (magenta) in the table";
        EXPECT_GT(hueFraction(im, 20, 40, 0.7f, 0.6f), 0.0004) << "valence-4 orange in the table and markers";
        EXPECT_GT(hueFraction(im, 130, 150, 0.6f, 0.5f), 0.0005) << "the green Gregory-cap outlines";
    });
}

// A click on an EV's row, headless: the camera on +-3% D around the valence-8 apex (control
// vertex 8), picked, with the star-shaped outline of its Gregory caps at a = 4.
TEST_F(ExplorerScreenshots, FocusOnExtraordinaryVertex) {
    const Image img = render("ev-focus", "--mesh bipyramid8.obj --camera cam-bipyramid.json --approx-level 4 "
                                         "--layers surface,gregory,tess-wire,spheres --opacity surface=0.6 "
                                         "--focus-vertex 8");
    compare("ev-focus", img, [](const Image& im) {
        EXPECT_GT(1.0 - backgroundFraction(im), 0.5) << "close up: the surface fills most of the view";
        EXPECT_GT(hueFraction(im, 130, 150, 0.6f, 0.5f), 0.0008) << "the green cap outline around the EV";
        EXPECT_GT(hueFraction(im, 340, 20, 0.25f), 0.05) << "the picked EV's inner sphere";
    });
}

// lfs(exact) - lfs(bfr) on the surface: both signs occur on this mesh at approx level 2.
TEST_F(ExplorerScreenshots, LfsDifferenceMap) {
    const Image img = render("lfs-diff", "--mesh bipyramid8.obj --camera cam-bipyramid.json --approx-level 2 "
                                         "--layers lfs-diff");
    compare("lfs-diff", img, [](const Image& im) {
        EXPECT_GT(1.0 - backgroundFraction(im), 0.15);
        EXPECT_GT(hueFraction(im, 340, 10, 0.5f, 0.3f), 0.01) << "red: exact lfs larger";
        EXPECT_GT(hueFraction(im, 215, 240, 0.4f, 0.3f), 0.01) << "blue: exact lfs smaller";
    });
}

// The inner MA by sphere status, with markers at focal (yellow) and singular (magenta) spheres.
TEST_F(ExplorerScreenshots, SphereStatusColouring) {
    const Image img = render("ma-status", "--mesh bipyramid8.obj --camera cam-bipyramid.json "
                                          "--layers ma-inner-status,control");
    compare("ma-status", img, [](const Image& im) {
        EXPECT_GT(hueFraction(im, 45, 55, 0.8f, 0.8f), 0.0003) << "focal markers";
        EXPECT_GT(hueFraction(im, 290, 310, 0.6f, 0.6f), 0.0003) << "singular markers";
    });
}

// The medial axis transform's radius function on the inner MA (viridis, log scale): on the
// cross the radius is largest at the MA's centre (the thick middle) and falls towards the
// sheet's rim, where the MA meets the surface: the soup shows both ends of the map.
TEST_F(ExplorerScreenshots, MedialRadiusColouring) {
    const Image img = render("ma-radius", "--mesh cross.obj --camera cam-cross-close.json --layers ma-inner-radius");
    compare("ma-radius", img, [](const Image& im) {
        EXPECT_GT(1.0 - backgroundFraction(im), 0.05);
        EXPECT_GT(hueFraction(im, 45, 65, 0.6f, 0.6f), 0.02) << "large radii, viridis yellow";
        EXPECT_GT(hueFraction(im, 230, 300, 0.3f, 0.1f), 0.0005) << "small radii, viridis purple";
    });
}

// The slice view (issue 14, teaching) on the default mesh: the clipping plane's section in a
// 2D window at the right, with the surface curve (near black), the inner (red) and outer
// (blue) MA curves, thin medial discs at foot points near the plane and the picked foot
// point (yellow) with its discs; the 3D view, cut by the same plane, keeps the left part.
TEST_F(ExplorerScreenshots, SliceViewOfTheDefaultMesh) {
    const std::string hand = (fs::path(SCREENSHOT_DIR).parent_path() / "assets" / "hand480.off").string();
    const int w = 1100, h = 700;
    const Image img = render("slice-view",
                             "--mesh '" + hand + "' --layers surface,ma-inner --opacity surface=0.35 "
                                 "--clip 0,90,0.28 --slice --slice-discs 16 --pick-vertex 126 --slice-svg slice-view.svg --no-timings",
                             w, h);
    // The same figure as SVG: the surface's two closed curves, MA polylines, 16 thin discs
    // per side at most and the picked foot's.
    {
        std::ifstream f(out() / "slice-view.svg");
        const std::string svg((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
        auto count = [](const std::string& text, const std::string& what) {
            std::size_t n = 0;
            for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
            return n;
        };
        auto group = [&](const std::string& id) {
            const std::size_t at = svg.find("<g id=\"" + id + "\"");
            return at == std::string::npos ? std::string() : svg.substr(at, svg.find("</g>", at) - at);
        };
        EXPECT_EQ(svg.rfind("<svg", 0), 0u);
        EXPECT_NE(svg.find("</svg>"), std::string::npos);
        const std::string surface = group("surface"), inner = group("inner-ma"), outer = group("outer-ma");
        EXPECT_EQ(count(surface, "<polygon"), 2u) << "two closed surface curves";
        EXPECT_EQ(count(surface, "<polyline"), 0u);
        EXPECT_GE(count(inner, "<poly"), 3u) << "inner MA curves";
        EXPECT_GE(count(outer, "<poly"), 2u) << "outer MA curves";
        EXPECT_GE(count(svg, "<circle"), 10u);
        EXPECT_LE(count(svg, "<circle"), 2u * 16u + 3u);
    }
    compare("slice-view", img, [](const Image& im) {
        // The slice window's figure: x in [w - 0.42 w - 8, w - 8) (SliceView::width), below its
        // four header rows.
        const int x0 = im.w - int(0.42f * float(im.w)) - 8 + 10, x1 = im.w - 18;
        long white = 0, ink = 0, red = 0, blue = 0, yellow = 0, total = 0;
        for (int y = 115; y < im.h - 20; ++y)
            for (int x = x0; x < x1; ++x) {
                const unsigned char* p = im.at(y * im.w + x);
                ++total;
                float hu, s, v;
                hsv(p, hu, s, v);
                if (p[0] >= 250 && p[1] >= 250 && p[2] >= 250) ++white;
                else if (v < 0.25f) ++ink;
                else if (s > 0.5f && v > 0.5f && (hu >= 345 || hu <= 15)) ++red;
                else if (s > 0.5f && v > 0.5f && hu >= 200 && hu <= 240) ++blue;
                else if (s > 0.6f && v > 0.8f && hu >= 40 && hu <= 60) ++yellow;
            }
        ASSERT_GT(total, 0);
        EXPECT_GT(double(white) / double(total), 0.6) << "the figure's white background";
        EXPECT_GT(double(ink) / double(total), 0.004) << "the surface curve, legend and scale bar";
        EXPECT_GT(double(red) / double(total), 0.002) << "the inner MA curves and discs";
        EXPECT_GT(double(blue) / double(total), 0.001) << "the outer MA curves and discs";
        EXPECT_GT(yellow, 20) << "the picked foot point";
        // The 3D view at the left is drawn too.
        long shape = 0;
        for (int y = 0; y < im.h; ++y)
            for (int x = 0; x < x0 - 30; ++x) {
                const unsigned char* p = im.at(y * im.w + x);
                if (!(p[0] >= 250 && p[1] >= 250 && p[2] >= 250)) ++shape;
            }
        EXPECT_GT(double(shape) / double(im.h * (x0 - 30)), 0.05) << "the cut hand in 3D";
    });
}

// The overlay layer (issue 12): a mesh file read with core's reader, shaded in the layer's
// orange with its edges dark over it; alone in --layers, so the orange can only come from it.
double darkFraction(const Image& im) {
    long dark = 0;
    for (int i = 0; i < im.pixels(); ++i) {
        float h, s, v;
        hsv(im.at(i), h, s, v);
        if (v < 0.45f) ++dark;
    }
    return double(dark) / im.pixels();
}

TEST_F(ExplorerScreenshots, OverlayShowsAMeshFileWithItsEdges) {
    const Image img = render("overlay", "--mesh cuboid.obj --camera cam-cuboid-close.json --layers overlay "
                                        "--overlay cuboid-level3.obj");
    compare("overlay", img, [](const Image& im) {
        EXPECT_GT(1.0 - backgroundFraction(im), 0.15);
        EXPECT_GT(hueFraction(im, 22, 45, 0.3f, 0.35f), 0.10) << "the overlay's shaded orange";
    });
    // Without edges (alias overlay-shaded) the same view has only its shading's dark pixels:
    // the edges are the difference.
    const Image shaded = render("overlay-shaded", "--mesh cuboid.obj --camera cam-cuboid-close.json "
                                                  "--layers overlay-shaded --overlay cuboid-level3.obj");
    EXPECT_GT(hueFraction(shaded, 22, 45, 0.3f, 0.35f), 0.10) << "the shaded overlay";
    EXPECT_GT(darkFraction(img), darkFraction(shaded) + 0.01) << "the overlay's edges";
}

// A file the reader refuses: one line naming the layer and the reason, exit 2, no image.
TEST_F(ExplorerScreenshots, OverlayOfABadFileFailsWithOneLine) {
    {
        std::ofstream f(out() / "bad-overlay.obj");
        f << "v 0 0 0\nv 1 0 0\nf 1 2 7\n";
    }
    const fs::path log = out() / "bad-overlay.log", png = out() / "bad-overlay.png";
    fs::remove(png);
    const std::string cmd = "cd '" + out().string() + "' && '" + std::string(EXPLORER_BIN) +
                            "' --headless --mesh cuboid.obj --layers overlay --overlay bad-overlay.obj --screenshot '" +
                            png.string() + "' > '" + log.string() + "' 2>&1";
    const int rc = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(rc));
    EXPECT_EQ(WEXITSTATUS(rc), 2);
    std::ifstream f(log);
    const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text.rfind("medialoop-explorer: error: overlay: corrupt mesh: ", 0), 0u) << text;
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
    EXPECT_FALSE(fs::exists(png));
}

// The limit surface coloured by the per-patch Bfr rate of `rates --from min` (computed by the
// worker because the colouring is shown): several viridis colours, and none of the grey the
// layer falls back to without rates.
TEST_F(ExplorerScreenshots, TessellationRateColouring) {
    const Image img = render("rates", "--mesh cross.obj --camera cam-cross-close.json --layers rates --eps 1");
    compare("rates", img, [](const Image& im) {
        EXPECT_GT(1.0 - backgroundFraction(im), 0.15);
        // Its patches have rates 9 and 10 (`medialoop rates cross.obj --eps 1 -l 4`): the two ends
        // of the map, viridis yellow and purple.
        EXPECT_GT(hueFraction(im, 48, 62, 0.6f, 0.6f), 0.02) << "the largest rate, viridis yellow";
        EXPECT_GT(hueFraction(im, 265, 300, 0.5f, 0.1f), 0.005) << "the smallest rate, viridis purple";
        long grey = 0, shape = 0;
        for (int i = 0; i < im.pixels(); ++i) {
            const unsigned char* p = im.at(i);
            if (p[0] >= 250 && p[1] >= 250 && p[2] >= 250) continue;
            ++shape;
            float h, s, v;
            hsv(p, h, s, v);
            if (s < 0.12f && v > 0.2f) ++grey;
        }
        ASSERT_GT(shape, 0);
        EXPECT_LT(double(grey) / double(shape), 0.02) << "patches without a rate (grey)";
    });
}

// An installed binary finds its shaders in <exe dir>/../share/medialoop/shaders (the layout
// cmake --install writes), a build tree's binary the source tree's; both render.
TEST_F(ExplorerScreenshots, ShadersNextToAnInstalledBinary) {
    const fs::path prefix = out() / "install-prefix";
    fs::remove_all(prefix);
    fs::create_directories(prefix / "bin");
    fs::copy_file(EXPLORER_BIN, prefix / "bin" / "medialoop-explorer");
    fs::create_directories(prefix / "share" / "medialoop");
    fs::copy(fs::path(SCREENSHOT_DIR).parent_path() / "shaders", prefix / "share" / "medialoop" / "shaders");
    const fs::path log = out() / "installed.log";
    const std::string bin = (prefix / "bin" / "medialoop-explorer").string();
    ASSERT_EQ(std::system(("'" + bin + "' --help > '" + log.string() + "' 2>&1").c_str()), 0);
    std::ifstream f(log);
    const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("--shader-dir TEXT=" + (prefix / "share" / "medialoop" / "shaders").string()), std::string::npos)
        << text;
    const fs::path png = out() / "installed.png";
    fs::remove(png);
    const std::string cmd = "cd '" + out().string() + "' && '" + bin +
                            "' --headless --no-cache --size 160x120 --mesh cuboid.obj --screenshot '" + png.string() +
                            "' > '" + log.string() + "' 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    Image img;
    ASSERT_TRUE(loadPng(png.string(), img));
    EXPECT_GT(1.0 - backgroundFraction(img), 0.05) << "the installed binary drew nothing";
}

// The layer registry drives --layers: an unknown name lists every key and alias in the
// registry's order, and exits 2 without an image.
TEST_F(ExplorerScreenshots, UnknownLayerListsTheRegistry) {
    const fs::path log = out() / "unknown-layer.log";
    const std::string cmd = "'" + std::string(EXPLORER_BIN) + "' --headless --mesh '" + (out() / "cuboid.obj").string() +
                            "' --screenshot '" + (out() / "unknown-layer.png").string() +
                            "' --layers surface,nope > '" + log.string() + "' 2>&1";
    const int rc = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(rc));
    EXPECT_EQ(WEXITSTATUS(rc), 2);
    std::ifstream f(log);
    const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("medialoop-explorer: error: unknown layer 'nope' (known: control, extraordinary, ev-panel, "
                        "surface, patches, ev-patches, lfs, lfs-diff, rates, curvature-gaussian, curvature-mean, "
                        "curvature-min, curvature-max, zebra, isophotes, lfs-source, tess-wire, gregory, ma-inner, "
                        "ma-inner-status, ma-inner-radius, ma-outer, ma-outer-status, ma-outer-radius, medial-mesh, "
                        "medial-mesh-outer, mat, mat-envelope, balls, eps, "
                        "eps-zebra, overlay, overlay-shaded, overlay-zebra, slice-3d, spheres, growth, eps-replay)"),
              std::string::npos)
        << text;
    EXPECT_FALSE(fs::exists(out() / "unknown-layer.png"));
}

// --- issue 14: batch renders, headless MSAA and transparency, curvature and zebra ---------

std::string readText(const fs::path& p) {
    std::ifstream f(p);
    return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

bool loadRgba(const std::string& path, int& w, int& h, std::vector<unsigned char>& rgba) {
    int n = 0;
    unsigned char* d = stbi_load(path.c_str(), &w, &h, &n, 4);
    if (!d) return false;
    rgba.assign(d, d + std::size_t(w) * std::size_t(h) * 4);
    stbi_image_free(d);
    return true;
}

// Fraction of pixels of A and B (same size) differing by more than the screenshot tolerance.
double differingFraction(const Image& a, const Image& b) {
    if (a.w != b.w || a.h != b.h) return 1.0;
    long n = 0;
    for (int i = 0; i < a.pixels(); ++i)
        for (int c = 0; c < 3; ++c)
            if (std::abs(int(a.at(i)[c]) - int(b.at(i)[c])) > kChannelTolerance) {
                ++n;
                break;
            }
    return double(n) / a.pixels();
}

// One jobs file, one process: a layer-set list (two jobs on one pipeline run, the second
// reusing it), a turntable, and three bad entries (a missing mesh, an unknown layer, an unknown
// field), each reported in one line and skipped while the rest render; the exit code says
// that some failed.
TEST_F(ExplorerScreenshots, BatchRendersTheGoodJobsAndSkipsTheBadOnes) {
    for (const char* f : {"batch-patches+control+extraordinary.png", "batch-ma-inner+control.png", "batch-missing.png", "batch-turn-000.png",
                          "batch-turn-001.png", "batch-turn-002.png", "batch-turn-003.png"})
        fs::remove(out() / f);
    {
        std::ofstream f(out() / "jobs.json");
        f << R"({"output_dir": ".",
  "defaults": {"size": "640x480", "camera": "cam-cuboid.json"},
  "jobs": [
    {"name": "batch", "mesh": "cuboid.obj", "layers": ["patches,control,extraordinary", "ma-inner,control"]},
    {"name": "batch-missing", "mesh": "no-such-mesh.obj", "layers": "surface"},
    {"name": "batch-bad-layer", "mesh": "cuboid.obj", "layers": "surface,nope"},
    {"name": "batch-bad-field", "mesh": "cuboid.obj", "colour": "red"},
    {"name": "batch-turn", "mesh": "cuboid.obj", "layers": "patches", "size": "320x240", "turntable": 4}
  ]})";
    }
    const std::string cmd = "cd '" + out().string() + "' && '" + std::string(EXPLORER_BIN) +
                            "' --headless --no-cache --batch jobs.json > batch.out 2> batch.log";
    const int rc = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(rc));
    EXPECT_EQ(WEXITSTATUS(rc), 1) << "some jobs failed: exit code 1";
    const std::string log = readText(out() / "batch.log");
    std::vector<std::string> lines;
    {
        std::istringstream in(log);
        for (std::string l; std::getline(in, l);) lines.push_back(l);
    }
    auto linesWith = [&](const std::string& a, const std::string& b) {
        return std::count_if(lines.begin(), lines.end(), [&](const std::string& l) {
            return l.find(a) != std::string::npos && l.find(b) != std::string::npos;
        });
    };
    EXPECT_EQ(linesWith("'batch-missing'", "failed: "), 1) << log;
    EXPECT_EQ(linesWith("'batch-bad-layer'", "failed: unknown layer 'nope'"), 1) << log;
    EXPECT_EQ(linesWith("'batch-bad-field'", "skipped: unknown field 'colour'"), 1) << log;
    EXPECT_EQ(linesWith("'batch-ma-inner+control'", "reused"), 1) << "the second job reuses the first's pipeline\n" << log;
    EXPECT_EQ(linesWith("batch: 3 of 6 jobs rendered", "3 failed"), 1) << log;
    EXPECT_EQ(lines.size(), 7u) << "one line per job and a summary\n" << log;
    EXPECT_FALSE(fs::exists(out() / "batch-missing.png"));

    Image patches, ma, refPatches, refMa;
    ASSERT_TRUE(loadPng((out() / "batch-patches+control+extraordinary.png").string(), patches));
    ASSERT_TRUE(loadPng((out() / "batch-ma-inner+control.png").string(), ma));
    EXPECT_GE(hueBins(patches, 0.004), 5) << "patch colours";
    EXPECT_GT(hueFraction(ma, 350, 15), 0.02) << "the inner-MA red";
    EXPECT_LT(hueBins(ma, 0.004), 3) << "no patch colours left over from the job before";
    // A batch job draws what the single --headless run of the same scene draws (the
    // references of the tests surface-patches and ma-inner).
    ASSERT_TRUE(loadPng((fs::path(SCREENSHOT_DIR) / "surface-patches.png").string(), refPatches));
    ASSERT_TRUE(loadPng((fs::path(SCREENSHOT_DIR) / "ma-inner.png").string(), refMa));
    EXPECT_LT(differingFraction(patches, refPatches), kMaxDifferingFraction);
    EXPECT_LT(differingFraction(ma, refMa), kMaxDifferingFraction);
    std::vector<Image> turn(4);
    for (int f = 0; f < 4; ++f) {
        char name[32];
        std::snprintf(name, sizeof name, "batch-turn-%03d.png", f);
        ASSERT_TRUE(loadPng((out() / name).string(), turn[std::size_t(f)])) << name;
        EXPECT_EQ(turn[std::size_t(f)].w, 320);
        EXPECT_GT(1.0 - backgroundFraction(turn[std::size_t(f)]), 0.05) << name;
    }
    // A quarter turn of the 2 x 1 x 1 cuboid about z changes the picture; a half turn shows
    // it again from the opposite side, the same outline.
    EXPECT_GT(differingFraction(turn[0], turn[1]), 0.05);
    EXPECT_NEAR(1.0 - backgroundFraction(turn[0]), 1.0 - backgroundFraction(turn[2]), 0.01);
}

// A jobs file that is not JSON: one error line, exit 2.
TEST_F(ExplorerScreenshots, BatchFileThatIsNotJsonFailsWithOneLine) {
    {
        std::ofstream f(out() / "jobs-bad.json");
        f << "{\"jobs\": [";
    }
    const std::string cmd = "cd '" + out().string() + "' && '" + std::string(EXPLORER_BIN) +
                            "' --headless --batch jobs-bad.json > batch-bad.log 2>&1";
    const int rc = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(rc));
    EXPECT_EQ(WEXITSTATUS(rc), 2);
    const std::string text = readText(out() / "batch-bad.log");
    EXPECT_EQ(text.rfind("medialoop-explorer: error: jobs file is not JSON: ", 0), 0u) << text;
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
}

// Headless --msaa 4: closer to a 4x4 supersampled render (drawn 4x larger, box-filtered
// down) than the single-sampled render is, at the silhouette (lines would not do: they stay
// one pixel wide at any size).
TEST_F(ExplorerScreenshots, HeadlessMsaaIsCloserToSupersampling) {
    const std::string scene = "--mesh cuboid.obj --camera cam-cuboid-close.json --layers patches";
    const Image msaa = render("msaa", scene + " --msaa 4", 320, 240);
    const Image plain = render("msaa-off", scene, 320, 240);
    const Image big = render("msaa-4x", scene, 1280, 960);
    ASSERT_EQ(big.w, 1280);
    EXPECT_EQ(readText(out() / "msaa.log").find("grants"), std::string::npos) << "fewer samples than asked for";
    auto error = [&](const Image& im) {
        double e = 0;
        for (int y = 0; y < im.h; ++y)
            for (int x = 0; x < im.w; ++x)
                for (int c = 0; c < 3; ++c) {
                    int sum = 0;
                    for (int dy = 0; dy < 4; ++dy)
                        for (int dx = 0; dx < 4; ++dx) sum += big.at((4 * y + dy) * big.w + 4 * x + dx)[c];
                    e += std::abs(im.at(y * im.w + x)[c] - sum / 16.0);
                }
        return e;
    };
    const double eMsaa = error(msaa), ePlain = error(plain);
    EXPECT_LT(eMsaa, 0.75 * ePlain) << "msaa " << eMsaa << ", single-sampled " << ePlain;
    compare("msaa", msaa, [](const Image& im) {
        EXPECT_GT(1.0 - backgroundFraction(im), 0.08);
        EXPECT_GE(hueBins(im, 0.004), 5) << "patch colours";
    });
}

// --transparent: the background has alpha 0, the translucent surface of the first look a
// partial alpha, and the PNG composited over white is the ordinary render.
TEST_F(ExplorerScreenshots, TransparentBackground) {
    const std::string scene = "--mesh cuboid.obj --camera cam-cuboid-close.json";
    const Image opaque = render("transparent-ref", scene);
    render("transparent", scene + " --transparent");
    int w = 0, h = 0;
    std::vector<unsigned char> rgba;
    ASSERT_TRUE(loadRgba((out() / "transparent.png").string(), w, h, rgba));
    ASSERT_EQ(w, opaque.w);
    long clear = 0, partial = 0, full = 0;
    Image over;
    over.w = w, over.h = h;
    over.rgb.resize(std::size_t(w) * std::size_t(h) * 3);
    for (int i = 0; i < w * h; ++i) {
        const unsigned char* p = rgba.data() + 4 * std::size_t(i);
        const int a = p[3];
        (a == 0 ? clear : a == 255 ? full : partial)++;
        for (int c = 0; c < 3; ++c)
            over.rgb[3 * std::size_t(i) + std::size_t(c)] = (unsigned char)std::lround((p[c] * a + 255.0 * (255 - a)) / 255.0);
    }
    const double n = double(w) * h;
    EXPECT_GT(clear / n, 0.3) << "the background";
    EXPECT_GT(partial / n, 0.05) << "the translucent surface";
    EXPECT_GT(full / n, 0.01) << "the opaque inner MA";
    EXPECT_LT(differingFraction(over, opaque), 0.01) << "over white it is the ordinary render";
}

// Gaussian curvature of the torus's limit surface: positive (red) on the outer half, negative
// (blue) on the inner half; the mean curvature is positive everywhere (R = 3 > 2r = 2).
TEST_F(ExplorerScreenshots, CurvatureColouringsOfATorus) {
    const Image k = render("curvature-gaussian", "--mesh torus.obj --camera cam-torus.json --layers curvature-gaussian --level 2");
    compare("curvature-gaussian", k, [](const Image& im) {
        EXPECT_GT(1.0 - backgroundFraction(im), 0.15);
        EXPECT_GT(hueFraction(im, 335, 360, 0.3f), 0.04) << "red: K > 0 on the outer half";
        EXPECT_GT(hueFraction(im, 215, 245, 0.3f), 0.04) << "blue: K < 0 on the inner half";
    });
    const Image hmean = render("curvature-mean", "--mesh torus.obj --camera cam-torus.json --layers curvature-mean --level 2");
    compare("curvature-mean", hmean, [](const Image& im) {
        EXPECT_GT(hueFraction(im, 335, 360, 0.3f), 0.08) << "red: H > 0";
        EXPECT_LT(hueFraction(im, 200, 260, 0.15f), 0.001) << "no blue: H > 0 everywhere";
    });
}

// Zebra stripes (reflection lines) on the cuboid's limit surface: black and white bands in
// about equal shares, many of them (transitions along the rows), no other colour.
TEST_F(ExplorerScreenshots, ZebraStripes) {
    const Image img = render("zebra", "--mesh cuboid.obj --camera cam-cuboid-close.json --layers zebra");
    compare("zebra", img, [](const Image& im) {
        long dark = 0, light = 0, shape = 0, transitions = 0, coloured = 0;
        for (int y = 0; y < im.h; ++y) {
            int last = -1;
            for (int x = 0; x < im.w; ++x) {
                const unsigned char* p = im.at(y * im.w + x);
                if (p[0] >= 250 && p[1] >= 250 && p[2] >= 250) {
                    last = -1;
                    continue;
                }
                ++shape;
                float h, s, v;
                hsv(p, h, s, v);
                coloured += s > 0.2f;
                const int band = v < 0.3f ? 0 : v > 0.75f ? 1 : -1;
                dark += band == 0;
                light += band == 1;
                if (band >= 0 && last >= 0 && band != last) ++transitions;
                if (band >= 0) last = band;
            }
        }
        ASSERT_GT(shape, im.pixels() / 8);
        EXPECT_LT(double(coloured) / shape, 0.01) << "zebra is black and white";
        EXPECT_GT(double(dark) / shape, 0.2) << "black stripes";
        EXPECT_GT(double(light) / shape, 0.2) << "white stripes";
        EXPECT_GT(transitions, 2 * im.h) << "many stripes, not two halves";
    });
}

// --- issue 14: the medial axis transform (union of balls, lfs source), zebra on outputs --------

// Pixels in the balls layer's violet (0.58, 0.40, 0.86), hue 264, under any shading.
double ballsFraction(const Image& im) { return hueFraction(im, 250, 280, 0.25f, 0.15f); }

bool isBackground(const unsigned char* p) { return p[0] >= 250 && p[1] >= 250 && p[2] >= 250; }

// The union of balls (the MAT's defining property): a few inner medial balls are beads along
// the torus's core circle, a few hundred fill out the solid, seen as the limit surface's own
// silhouette, and no ball shows where the surface does not (they are inside it).
TEST_F(ExplorerScreenshots, UnionOfBallsFillsTheTorusAsTheCountGrows) {
    const std::string common = "--mesh torus.obj --camera cam-torus.json --level 2";
    const Image few = render("balls-few", common + " --layers balls --balls 6");
    const Image many = render("balls-many", common + " --layers balls --balls 300");
    const Image surface = render("balls-surface", common + " --layers surface");
    compare("balls-few", few, [](const Image& im) { EXPECT_GT(ballsFraction(im), 0.02) << "the balls' violet"; });
    compare("balls-many", many, [](const Image& im) { EXPECT_GT(ballsFraction(im), 0.12) << "the balls' violet"; });
    EXPECT_GT(ballsFraction(many), 1.5 * ballsFraction(few)) << "more balls cover more";
    long shape = 0, covered = 0, outside = 0;
    for (int i = 0; i < surface.pixels(); ++i) {
        const bool inShape = !isBackground(surface.at(i)), ball = !isBackground(many.at(i));
        shape += inShape;
        covered += inShape && ball;
        outside += ball && !inShape;
    }
    ASSERT_GT(shape, surface.pixels() / 10);
    EXPECT_GT(double(covered) / double(shape), 0.9) << "300 balls fill the torus's silhouette";
    EXPECT_LT(double(outside) / double(shape), 0.01) << "balls poke out of the surface";
}

// The surface coloured by which MA sets lfs, on the default mesh: the inner MA (red) over most
// of the hand, the outer MA (blue) in the gaps between the fingers and the thumb, where the
// outer soup runs close to the surface. (The cross prism's concave edges are too rounded in
// the limit: the inner MA sets lfs everywhere on it.)
TEST_F(ExplorerScreenshots, LfsSourceShowsBothSoupsOnTheHand) {
    const std::string hand = (fs::path(SCREENSHOT_DIR).parent_path() / "assets" / "hand480.off").string();
    const Image img = render("lfs-source", "--mesh '" + hand + "' --level 3 --layers lfs-source");
    compare("lfs-source", img, [](const Image& im) {
        EXPECT_GT(1.0 - backgroundFraction(im), 0.12);
        EXPECT_GT(hueFraction(im, 350, 15, 0.4f, 0.2f), 0.08) << "red: the inner MA sets lfs";
        EXPECT_GT(hueFraction(im, 205, 235, 0.4f, 0.2f), 0.005) << "blue: the outer MA sets lfs";
    });
}

// Black-white stripes over the shape, few coloured pixels, many stripe transitions along rows:
// the zebra checks of the limit surface's test, for any layer.
void expectZebra(const Image& im, double minShape) {
    long dark = 0, light = 0, shape = 0, transitions = 0, coloured = 0;
    for (int y = 0; y < im.h; ++y) {
        int last = -1;
        for (int x = 0; x < im.w; ++x) {
            const unsigned char* p = im.at(y * im.w + x);
            if (isBackground(p)) {
                last = -1;
                continue;
            }
            ++shape;
            float h, s, v;
            hsv(p, h, s, v);
            coloured += s > 0.2f;
            const int band = v < 0.3f ? 0 : v > 0.75f ? 1 : -1;
            dark += band == 0;
            light += band == 1;
            if (band >= 0 && last >= 0 && band != last) ++transitions;
            if (band >= 0) last = band;
        }
    }
    ASSERT_GT(shape, long(minShape * im.pixels()));
    EXPECT_LT(double(coloured) / shape, 0.01) << "zebra is black and white";
    EXPECT_GT(double(dark) / shape, 0.15) << "black stripes";
    EXPECT_GT(double(light) / shape, 0.15) << "white stripes";
    EXPECT_GT(transitions, im.h) << "many stripes";
}

// Reflection lines on the outputs: the eps-sampled mesh and a mesh file (the overlay), from
// their angle-weighted vertex normals; the ordinary colourings of both layers are unchanged
// (eps-over-surface, overlay).
TEST_F(ExplorerScreenshots, ZebraOnTheEpsMeshAndTheOverlay) {
    const Image eps = render("eps-zebra", "--mesh cuboid.obj --camera cam-cuboid-close.json --layers eps-zebra --eps 0.5");
    compare("eps-zebra", eps, [](const Image& im) { expectZebra(im, 0.125); });
    const Image overlay = render("overlay-zebra", "--mesh cuboid.obj --camera cam-cuboid-close.json "
                                                  "--layers overlay-zebra --overlay cuboid-level3.obj");
    compare("overlay-zebra", overlay, [](const Image& im) { expectZebra(im, 0.125); });
}

// --readout (figures): the picked sphere's readout as a text box at the bottom left of the 3D
// view, without the panel; the rest of the picture is the render without it.
TEST_F(ExplorerScreenshots, ReadoutBoxForFigures) {
    const std::string common = "--mesh cuboid.obj --camera cam-cuboid-close.json --layers surface,spheres --pick-vertex 5";
    const Image with = render("readout", common + " --readout");
    const Image without = render("readout-off", common);
    ASSERT_EQ(with.pixels(), without.pixels());
    // The box: six lines of 13 px text, at most 300 px wide, in the bottom-left corner.
    const int boxW = 300, boxH = 6 * 13 + 30;
    long differsIn = 0, differsOut = 0, inPixels = 0;
    for (int y = 0; y < with.h; ++y)
        for (int x = 0; x < with.w; ++x) {
            const unsigned char *a = with.at(y * with.w + x), *b = without.at(y * with.w + x);
            const bool differs = std::abs(int(a[0]) - int(b[0])) + std::abs(int(a[1]) - int(b[1])) +
                                     std::abs(int(a[2]) - int(b[2])) > 24;
            const bool in = x < boxW && y >= with.h - boxH;
            inPixels += in;
            (in ? differsIn : differsOut) += differs;
        }
    EXPECT_GT(double(differsIn) / double(inPixels), 0.05) << "the readout box";
    EXPECT_EQ(differsOut, 0) << "the readout stays in its corner";
    compare("readout", with, [&](const Image& im) {
        long dark = 0;  // the text
        for (int y = im.h - boxH; y < im.h; ++y)
            for (int x = 0; x < boxW; ++x) dark += im.at(y * im.w + x)[0] < 80;
        EXPECT_GT(dark, 300) << "the readout's text";
    });
}

// Image X columns [X0, X0 + W), rows from Y0 down, as an image of its own.
Image crop(const Image& im, int x0, int y0, int w, int h) {
    Image c;
    c.w = w, c.h = h;
    c.rgb.resize(std::size_t(w) * std::size_t(h) * 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            std::copy_n(im.at((y0 + y) * im.w + x0 + x), 3, c.rgb.data() + 3 * (std::size_t(y) * std::size_t(w) + std::size_t(x)));
    return c;
}

// Side by side (issue 14): the shown run A (level 2) left and run B (--compare-with level=6)
// right, one camera. Each half must be the render of its run alone at half the width (below
// the labels, beside the seam): the same camera, layers and opacity, and B really its own run;
// and the halves must differ, level 2's soup being coarser.
TEST_F(ExplorerScreenshots, SideBySideHalvesAreTheTwoRunsFromOneCamera) {
    const std::string common = "--mesh cross.obj --camera cam-cross.json --layers surface,ma-inner "
                               "--opacity surface=0.35";
    const Image both = render("side-by-side", common + " --level 2 --compare-with level=6 --side-by-side", 640, 320);
    const Image a = render("side-by-side-a", common + " --level 2", 320, 320);
    const Image b = render("side-by-side-b", common + " --level 6", 320, 320);
    ASSERT_EQ(both.w, 640);
    const int top = 24;  // the labels
    // Two columns beside the seam (its antialiased line) are left out.
    const Image left = crop(both, 0, top, 318, 320 - top), right = crop(both, 322, top, 318, 320 - top);
    EXPECT_LT(differingFraction(left, crop(a, 0, top, 318, 320 - top)), 0.001) << "left half is run A";
    EXPECT_LT(differingFraction(right, crop(b, 2, top, 318, 320 - top)), 0.001) << "right half is run B";
    EXPECT_GT(differingFraction(left, right), 0.005) << "the two levels' medial axes differ";
    compare("side-by-side", both, [](const Image& im) {
        EXPECT_GT(hueFraction(crop(im, 0, 24, 320, 296), 340, 15, 0.35f, 0.2f), 0.01) << "A's inner MA (red)";
        EXPECT_GT(hueFraction(crop(im, 320, 24, 320, 296), 340, 15, 0.35f, 0.2f), 0.01) << "B's inner MA (red)";
        long dark = 0;  // the labels' text
        for (int y = 0; y < 24; ++y)
            for (int x = 0; x < im.w; ++x) dark += im.at(y * im.w + x)[0] < 80;
        EXPECT_GT(dark, 100) << "both halves are labelled";
    });
}

// --compare-with: a bad spec is one line and exit 2.
TEST_F(ExplorerScreenshots, BadComparisonSpecFailsWithOneLine) {
    for (const char* spec : {"level=0", "colour=red", "method=voronoi", "eps=2", "level"}) {
        const std::string cmd = "'" + std::string(EXPLORER_BIN) + "' --headless --mesh '" + (out() / "cross.obj").string() +
                                "' --screenshot '" + (out() / "never.png").string() + "' --compare-with " + spec +
                                " > '" + (out() / "bad-spec.log").string() + "' 2>&1";
        const int rc = std::system(cmd.c_str());
        EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 2) << spec;
        const std::string log = readText(out() / "bad-spec.log");
        EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << spec << ": " << log;
        EXPECT_NE(log.find("--compare-with"), std::string::npos) << log;
        EXPECT_FALSE(fs::exists(out() / "never.png"));
    }
}

// --- issue 14: step-by-step replays (sphere growth, eps-recursion) ----------------------------

// Pixels in the growth layer's green (0.15, 0.78, 0.35), hue 138, as a translucent ball over the
// grey surface.
double growthBallFraction(const Image& im) { return hueFraction(im, 115, 160, 0.2f, 0.2f); }

// The picked foot point's inner sphere search on the cuboid: step 0 is the first bound's large
// ball with the orange point that rejects it, the last step the sphere found; both show the
// ball's green and the yellow foot point, and they are different pictures.
TEST_F(ExplorerScreenshots, SphereGrowthReplayFirstAndLastStep) {
    const std::string common = "--mesh cuboid.obj --camera cam-cuboid-close.json --layers surface,growth "
                               "--opacity surface=0.3 --pick-vertex 20 --growth-side inner";
    const Image first = render("growth-step0", common + " --growth-step 0");
    const Image last = render("growth-last", common + " --growth-step -1");
    auto checks = [](const Image& im) {
        EXPECT_GT(1.0 - backgroundFraction(im), 0.15);
        EXPECT_GT(growthBallFraction(im), 0.01) << "the growth ball's green";
        EXPECT_GT(hueFraction(im, 50, 70, 0.6f, 0.8f), 0.00005) << "the yellow foot point";
    };
    compare("growth-step0", first, checks);
    compare("growth-last", last, checks);
    EXPECT_GT(hueFraction(first, 18, 35, 0.85f, 0.8f), 0.00005) << "the orange point that forces the shrink";
    EXPECT_GT(differingFraction(first, last), 0.02) << "step 0 and the last step look alike";
    EXPECT_GT(growthBallFraction(first), growthBallFraction(last)) << "the first ball is the larger";
}

// Issue 22/23: with the spheres from a warm cache the run had no patch BVH, and the replay said
// "--growth-step needs a picked foot point" although --pick-vertex was given. Now the second,
// cached run replays the same search: the same picture as the run that computed the spheres.
TEST_F(ExplorerScreenshots, SphereGrowthReplayWorksWithTheSpheresFromTheCache) {
    const fs::path cache = out() / "growth-cache";
    fs::remove_all(cache);
    auto run = [&](const std::string& name) {
        const fs::path png = out() / (name + ".png");
        const std::string cmd = "cd '" + out().string() + "' && MEDIALOOP_CACHE_DIR='" + cache.string() + "' '" +
                                std::string(EXPLORER_BIN) + "' --headless --size 320x200 --mesh cuboid.obj "
                                "--camera cam-cuboid-close.json --layers surface,growth --opacity surface=0.3 --pick-vertex 20 --growth-side inner --growth-step -1 "
                                "--lfs-error-target 0 --screenshot '" + png.string() + "' > '" + name + ".log' 2>&1";
        EXPECT_EQ(std::system(cmd.c_str()), 0) << readText(out() / (name + ".log"));
        Image img;
        EXPECT_TRUE(loadPng(png.string(), img));
        return img;
    };
    const Image computed = run("growth-cold-cache"), cached = run("growth-warm-cache");
    ASSERT_TRUE(fs::exists(cache) && !fs::is_empty(cache)) << "the first run stored no cache entry";
    ASSERT_GT(cached.pixels(), 0);
    EXPECT_GT(growthBallFraction(cached), 0.005) << "no growth ball from the cached run";
    EXPECT_LT(differingFraction(computed, cached), 1e-4) << "the cached run replays another search";
}

// Issue 22: `--slice-svg /proc/nope.svg --screenshot out.png` exited 2 after writing out.png; both
// files are now written together or not at all, and a clip offset outside -1..1 is refused.
TEST_F(ExplorerScreenshots, ScreenshotAndSliceSvgAppearTogetherOrNotAtAll) {
    const fs::path png = out() / "pair.png", svg = out() / "pair.svg";
    fs::remove(png), fs::remove(svg);
    auto run = [&](const std::string& args) {
        const fs::path log = out() / "pair.log";
        const std::string cmd = "cd '" + out().string() + "' && '" + std::string(EXPLORER_BIN) +
                                "' --headless --no-cache --size 320x200 --mesh cross.obj --slice " + args + " > '" +
                                log.string() + "' 2>&1";
        const int rc = std::system(cmd.c_str());
        return std::pair{WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, readText(log)};
    };
    auto [rc, text] = run("--clip 0,90,0 --screenshot '" + png.string() + "' --slice-svg /proc/nope/slice.svg");
    EXPECT_EQ(rc, 2) << text;
    EXPECT_NE(text.find("slice.svg"), std::string::npos) << text;
    EXPECT_FALSE(fs::exists(png)) << "the PNG was written although the SVG failed";
    std::tie(rc, text) = run("--clip 0,90,5 --screenshot '" + png.string() + "'");
    EXPECT_EQ(rc, 2) << text;
    EXPECT_NE(text.find("offset in [-1, 1]"), std::string::npos) << text;
    std::tie(rc, text) = run("--clip 0,90,0 --screenshot '" + png.string() + "' --slice-svg '" + svg.string() + "'");
    EXPECT_EQ(rc, 0) << text;
    EXPECT_TRUE(fs::exists(png) && fs::exists(svg));
    EXPECT_NE(readText(svg).find("</svg>"), std::string::npos);
}

// Issue 22: the headless explorer dropped the warnings the CLI prints (a self-intersecting
// limit surface, a mesh turned outwards); the same lines now go to stderr.
TEST_F(ExplorerScreenshots, HeadlessRunsPrintTheMeshWarnings) {
    std::ostringstream inverted;
    std::istringstream obj(readText(out() / "cuboid.obj"));
    for (std::string line; std::getline(obj, line);) {
        std::istringstream in(line);
        std::string tag, a, b, c;
        in >> tag;
        if (tag == "f" && (in >> a >> b >> c)) inverted << "f " << a << ' ' << c << ' ' << b << '\n';
        else inverted << line << '\n';
    }
    std::ofstream(out() / "cuboid-inwards.obj") << inverted.str();
    const fs::path log = out() / "warnings.log";
    const std::string cmd = "cd '" + out().string() + "' && '" + std::string(EXPLORER_BIN) +
                            "' --headless --no-cache --size 160x100 --mesh cuboid-inwards.obj --screenshot warnings.png > '" +
                            log.string() + "' 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << readText(log);
    EXPECT_NE(readText(log).find("medialoop-explorer: warning: faces were oriented inwards"), std::string::npos) << readText(log);
}

// Issue 22: the eps and rates layers at eps = 1e-3 ran for hours (the CLI refuses the same
// --eps with its estimate); the explorer now refuses it the same way, in one line.
TEST_F(ExplorerScreenshots, AnEpsTooSmallForTheMachineIsRefusedWithItsEstimate) {
    for (const char* layer : {"eps", "rates"}) {
        const fs::path log = out() / "tiny-eps.log";
        const std::string cmd = "cd '" + out().string() + "' && '" + std::string(EXPLORER_BIN) +
                                "' --headless --no-cache --size 160x100 --mesh cuboid.obj --layers " + std::string(layer) +
                                " --eps 1e-3 --screenshot tiny-eps.png > '" + log.string() + "' 2>&1";
        const int rc = std::system(cmd.c_str());
        EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 2) << layer << ": " << readText(log);
        EXPECT_NE(readText(log).find("eps 0.001 would need ~"), std::string::npos) << readText(log);
        EXPECT_FALSE(fs::exists(out() / "tiny-eps.png"));
    }
}

// Bad replay values are one line and exit 2: a side that is none, a step past the last, a
// step without a pick, a patch that is none.
TEST_F(ExplorerScreenshots, ReplayFlagsWithBadValuesFailWithOneLine) {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"--pick-vertex 20 --growth-side sideways", "--growth-side"},
        {"--pick-vertex 20 --growth-step 100000", "--growth-step 100000"},
        {"--growth-step 1", "--growth-step"},
        {"--pick-vertex 20 --growth-step -3", "--growth-step"},
        {"--eps-patch 100000", "--eps-patch 100000"},
        {"--eps-patch 3 --eps-step 100000", "--eps-step 100000"},
        {"--eps-step 2", "--eps-step"},
    };
    for (const auto& [args, mention] : cases) {
        const fs::path log = out() / "bad-replay.log";
        const std::string cmd = "'" + std::string(EXPLORER_BIN) + "' --headless --no-cache --mesh '" +
                                (out() / "cuboid.obj").string() + "' --screenshot '" + (out() / "never.png").string() +
                                "' " + args + " > '" + log.string() + "' 2>&1";
        const int rc = std::system(cmd.c_str());
        EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 2) << args;
        const std::string text = readText(log);
        EXPECT_EQ(text.rfind("medialoop-explorer: error: ", 0), 0u) << args << ": " << text;
        EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << args << ": " << text;
        EXPECT_NE(text.find(mention), std::string::npos) << args << ": " << text;
        EXPECT_FALSE(fs::exists(out() / "never.png")) << args;
    }
}

// One patch's eps-recursion with the seed criterion (an enclosing ball at every step): early,
// the current sub-triangle (red: split) inside its orange ball; at the last step the accepted
// leaves (teal) tile the patch, the current one green.
TEST_F(ExplorerScreenshots, EpsRecursionReplayOfAPatch) {
    const std::string common = "--mesh cuboid.obj --camera cam-cuboid-close.json --layers surface,eps-replay "
                               "--criterion seed --eps 0.5 --eps-patch 6";
    const Image first = render("eps-replay-step0", common + " --eps-step 0");
    const Image last = render("eps-replay-last", common + " --eps-step -1");
    compare("eps-replay-step0", first, [](const Image& im) {
        // Patch 6 faces the camera: step 0 is the whole patch, split, in a ball larger than the shape.
        EXPECT_GT(hueFraction(im, 20, 45, 0.3f, 0.3f), 0.05) << "the enclosing ball's orange";
        EXPECT_GT(hueFraction(im, 0, 17, 0.4f, 0.3f), 0.01) << "the split sub-triangle's red";
    });
    compare("eps-replay-last", last, [](const Image& im) {
        EXPECT_GT(hueFraction(im, 170, 200, 0.25f, 0.4f), 0.02) << "accepted leaves (seed: teal)";
        EXPECT_GT(hueFraction(im, 100, 150, 0.3f, 0.3f), 0.00005) << "the accepted current sub-triangle (green)";
    });
    EXPECT_GT(differingFraction(first, last), 0.05);
}

// The slice view's section in the 3D view (layer slice-3d): the cross cut at mid-height shows
// its inner MA's section and inner discs (red) and the outer MA's rays at the concave corners
// with their discs (blue) over a grey surface that has neither colour without the layer.
TEST_F(ExplorerScreenshots, SliceIn3dDrawsTheSectionInThePlane) {
    const std::string common = "--mesh cross.obj --camera cam-cross.json --clip 0,90,0 --layers surface";
    const Image plain = render("slice-3d-plain", common);
    const Image img = render("slice-3d", common + ",slice-3d");
    EXPECT_LT(hueFraction(plain, 340, 15, 0.35f, 0.2f), 0.0005);
    EXPECT_LT(hueFraction(plain, 200, 240, 0.35f, 0.2f), 0.0005);
    EXPECT_GT(differingFraction(plain, img), 0.02);
    compare("slice-3d", img, [](const Image& im) {
        EXPECT_GT(hueFraction(im, 340, 15, 0.2f, 0.2f), 0.003) << "inner section and discs (red)";
        EXPECT_GT(hueFraction(im, 200, 240, 0.2f, 0.2f), 0.003) << "outer rays and discs (blue)";
    });
}

}  // namespace

// --- issue 23: one scene per run, legends in the picture ----------------------------------

namespace {
// Green Gregory-cap outline, violet balls: fractions of a half of a 640 x 320 side-by-side
// picture below its labels.
double halfHue(const Image& im, int half, float h0, float h1, float sMin, float vMin) {
    return hueFraction(crop(im, half * 322, 24, 318, im.h - 24), h0, h1, sMin, vMin);
}
}  // namespace

// Side by side with differing evaluators and approx levels: A (Bfr, a = 2) has its large cap
// outlines, B (exact, a = 5) only the small ones of its own level (B's half drew A's state).
TEST_F(ExplorerScreenshots, SideBySideEachHalfShowsItsOwnEvaluatorAndCaps) {
    const Image im = render("sbs-caps", "--mesh bipyramid8.obj --camera cam-bipyramid.json --layers surface,gregory "
                                        "--approx-level 2 --compare-with evaluator=exact,approx-level=5 --side-by-side",
                            640, 320);
    const double a = halfHue(im, 0, 130, 150, 0.6f, 0.5f), b = halfHue(im, 1, 130, 150, 0.6f, 0.5f);
    EXPECT_GT(a, 0.002) << "A's caps at a = 2";
    EXPECT_GT(a, 4 * b) << "B's caps at a = 5 are much smaller: left " << a << ", right " << b;
    EXPECT_GT(1.0 - backgroundFraction(crop(im, 322, 24, 318, 296)), 0.3) << "B's surface is drawn";
}

// lfs A - B with differing approx levels: the one difference on both halves, the same signs in
// the same places (B's half showed B - A, or nearly white against an old A).
TEST_F(ExplorerScreenshots, SideBySideLfsDifferenceIsTheSameOnBothHalves) {
    const Image im = render("sbs-lfs-diff", "--mesh bipyramid8.obj --camera cam-bipyramid.json --layers lfs-diff "
                                            "--approx-level 2 --compare-with approx-level=6 --side-by-side",
                            640, 320);
    const double redA = halfHue(im, 0, 340, 10, 0.5f, 0.3f), redB = halfHue(im, 1, 340, 10, 0.5f, 0.3f);
    const double blueA = halfHue(im, 0, 205, 245, 0.12f, 0.3f), blueB = halfHue(im, 1, 205, 245, 0.12f, 0.3f);
    EXPECT_GT(redA, 0.01);
    EXPECT_GT(blueA, 0.002);
    EXPECT_NEAR(redB, redA, 0.3 * redA) << "B's half has A's red (lfs(A) larger)";
    EXPECT_NEAR(blueB, blueA, 0.3 * blueA) << "and A's blue";
}

// Ball counts per run: --balls 3 for A, --balls-b 300 for B (the slider changed A only; now each
// run has its own count, or both follow it when linked).
TEST_F(ExplorerScreenshots, SideBySideEachHalfHasItsOwnBallCount) {
    const std::string common = "--mesh torus.obj --camera cam-torus.json --layers balls --compare-with level=6 "
                               "--side-by-side --balls 3";
    const Image own = render("sbs-balls", common + " --balls-b 300", 640, 320);
    const double a = halfHue(own, 0, 250, 290, 0.2f, 0.2f), b = halfHue(own, 1, 250, 290, 0.2f, 0.2f);
    EXPECT_GT(a, 0.02) << "A's three balls";
    EXPECT_GT(b, 2.5 * a) << "B's 300 balls fill the torus: left " << a << ", right " << b;
    const Image linked = render("sbs-balls-linked", common, 640, 320);
    const double la = halfHue(linked, 0, 250, 290, 0.2f, 0.2f), lb = halfHue(linked, 1, 250, 290, 0.2f, 0.2f);
    EXPECT_NEAR(lb, la, 0.5 * la) << "linked: both halves three balls";
}

// --legend: the visible layers' colour bar (lfs in D), marker and status legends in the picture
// without the panel, in a box at the top right; nothing else differs from the render without.
TEST_F(ExplorerScreenshots, LegendInThePictureWithoutThePanel) {
    const std::string args = "--mesh bipyramid8.obj --camera cam-bipyramid-far.json --layers lfs,extraordinary";
    const Image with = render("legend", args + " --legend", 640, 400);
    const Image without = render("legend-none", args, 640, 400);
    const int boxX = 640 - 260, boxH = 150;
    EXPECT_LT(differingFraction(crop(with, 0, boxH, 640, 400 - boxH), crop(without, 0, boxH, 640, 400 - boxH)), 0.001)
        << "below the box the picture is unchanged";
    EXPECT_LT(differingFraction(crop(with, 0, 0, boxX, boxH), crop(without, 0, 0, boxX, boxH)), 0.001)
        << "left of the box the picture is unchanged";
    const Image box = crop(with, boxX, 0, 260, boxH);
    EXPECT_GT(differingFraction(box, crop(without, boxX, 0, 260, boxH)), 0.08) << "the legend box is there";
    EXPECT_GE(hueBins(box, 0.002), 4) << "the viridis bar and the valence swatches";
    long dark = 0;
    for (int i = 0; i < box.pixels(); ++i) dark += box.at(i)[0] < 60 && box.at(i)[1] < 60 && box.at(i)[2] < 60;
    EXPECT_GT(dark, 150) << "the legend's text (titles, units, range)";
}

// The slice view's SVG: a legend and a scale bar in units of D (the exported figure had none).
TEST_F(ExplorerScreenshots, SliceSvgHasALegendAndAScaleBar) {
    const fs::path svg = out() / "slice-legend.svg";
    fs::remove(svg);
    render("slice-legend", "--mesh cuboid.obj --camera cam-cuboid.json --clip 0,90,0.1 --slice --slice-svg '" +
                               svg.string() + "'");
    const std::string text = readText(svg);
    EXPECT_NE(text.find("<g id=\"legend\""), std::string::npos);
    EXPECT_NE(text.find("inner MA</text>"), std::string::npos);
    EXPECT_NE(text.find("limit surface</text>"), std::string::npos);
    EXPECT_NE(text.find("<g id=\"scale-bar\""), std::string::npos);
    EXPECT_NE(text.find(" D</text>"), std::string::npos) << "the scale bar's length in units of D";
}

// The sphere-status legend in the MA layer's row fits the panel: it followed the radio buttons on
// their line and was cut at the panel's edge ("conv f"), the singular (magenta) entry not shown.
TEST_F(ExplorerScreenshots, SphereStatusLegendFitsThePanel) {
    const Image im = render("status-legend-panel", "--mesh bipyramid8.obj --camera cam-bipyramid.json "
                                                   "--layers ma-inner-status --ui --no-timings --assets-dir .",
                            1024, 1100);
    // The panel only (the 3D view has magenta markers), left of its scroll bar.
    const Image panel = crop(im, 0, 0, 340, 1100);
    EXPECT_GT(hueFraction(panel, 290, 310, 0.6f, 0.6f), 0.00005) << "the magenta 'singular' entry inside the panel";
}

// The EV markers sit on the limit surface (its points at the control vertices), not at the
// control vertices, which lie off it: on the hand, many were drawn beside the silhouette.
// Every marker pixel of the markers alone must fall on the surface's own silhouette, up to
// the markers on the silhouette (half out) and the point size.
TEST_F(ExplorerScreenshots, ExtraordinaryVertexMarkersAreOnTheLimitSurface) {
    const std::string hand = (fs::path(SCREENSHOT_DIR).parent_path() / "assets" / "hand480.off").string();
    const Image surface = render("ev-markers-surface", "--mesh '" + hand + "' --layers surface");
    const Image markers = render("ev-markers-alone", "--mesh '" + hand + "' --layers extraordinary");
    ASSERT_EQ(surface.pixels(), markers.pixels());
    auto isBackground = [](const unsigned char* p) { return p[0] >= 250 && p[1] >= 250 && p[2] >= 250; };
    long marker = 0, outside = 0;
    for (int i = 0; i < markers.pixels(); ++i) {
        if (isBackground(markers.at(i))) continue;
        ++marker;
        outside += isBackground(surface.at(i));
    }
    ASSERT_GT(marker, 300) << "the hand's 150 EV markers";
    EXPECT_LT(double(outside) / double(marker), 0.08) << outside << " of " << marker << " marker pixels off the surface";
}

// The clean medial mesh (issue 25) of the cross prism: its sheets in the radius's viridis, all
// inside the shape's silhouette (rendered apart), with junction curves in red where the
// prism's four arms meet.
TEST_F(ExplorerScreenshots, MedialMeshInsideTheShape) {
    const std::string common = "--mesh cross.obj --camera cam-cross-close.json";
    const Image mesh = render("medial-mesh", common + " --layers medial-mesh");
    const Image surface = render("medial-mesh-surface", common + " --layers surface");
    compare("medial-mesh", mesh, [](const Image& im) {
        EXPECT_GT(1.0 - backgroundFraction(im), 0.05) << "the sheets";
        EXPECT_GT(hueFraction(im, 45, 200, 0.3f, 0.3f), 0.03) << "viridis of the radius";
        EXPECT_GT(hueFraction(im, 345, 360, 0.6f, 0.4f) + hueFraction(im, 0, 12, 0.6f, 0.4f), 0.0002) << "junction edges";
    });
    long inShape = 0, meshPixels = 0;
    for (int i = 0; i < mesh.pixels(); ++i) {
        if (isBackground(mesh.at(i))) continue;
        ++meshPixels;
        inShape += !isBackground(surface.at(i));
    }
    ASSERT_GT(meshPixels, 0);
    EXPECT_GT(double(inShape) / double(meshPixels), 0.995) << "the medial mesh lies inside the surface";
}

// The simplified MAT with its envelope (spheres, cones, slabs): the envelope fills the torus's
// silhouette and stays inside it, as the union of the medial balls does. Checked on the render
// alone (the envelope is translucent, and transparency may be drawn differently in time).
TEST_F(ExplorerScreenshots, MatEnvelopeFillsTheShape) {
    const std::string common = "--mesh torus.obj --camera cam-torus.json --level 3";
    const Image mat = render("mat-envelope", common + " --layers mat-envelope --mat-spheres 60 --opacity medial-mesh=1");
    const Image surface = render("mat-surface", common + " --layers surface");
    long shape = 0, covered = 0, outside = 0;
    for (int i = 0; i < surface.pixels(); ++i) {
        const bool inShape = !isBackground(surface.at(i)), envelope = !isBackground(mat.at(i));
        shape += inShape;
        covered += inShape && envelope;
        outside += envelope && !inShape;
    }
    ASSERT_GT(shape, surface.pixels() / 10);
    EXPECT_GT(double(covered) / double(shape), 0.9) << "the envelope of 60 spheres fills the torus";
    EXPECT_LT(double(outside) / double(shape), 0.02) << "the envelope pokes out of the surface";
}

// Issue 23: the EV table's filter and sort without a window (--ev-table, batch "ev_table"): the
// panel in the picture shows the filtered table and --ev-table-csv / "ev_table_csv" write its
// rows. The bipyramid has two valence-8 EVs (the apexes) and eight valence-4 ones.
TEST_F(ExplorerScreenshots, EvTableFilterWithoutAWindow) {
    const auto rowsOf = [](const std::string& csv) {
        std::vector<std::vector<std::string>> rows;
        std::istringstream in(csv);
        std::string line;
        std::getline(in, line);  // the header
        while (std::getline(in, line)) {
            std::vector<std::string> cells;
            std::istringstream l(line);
            std::string c;
            while (std::getline(l, c, ',')) cells.push_back(c);
            rows.push_back(cells);
        }
        return rows;
    };
    const std::string common = "--mesh bipyramid8.obj --camera cam-bipyramid-far.json --approx-level 3 "
                               "--layers surface,ev-panel --compare --ui --no-timings --assets-dir . ";
    fs::remove(out() / "ev-all.csv");
    fs::remove(out() / "ev-8.csv");
    const Image all = render("ev-table-all", common + "--ev-table-csv ev-all.csv", 1024, 640);
    const Image eight = render("ev-table-8", common + "--ev-table valence=8,sort=in-asc --ev-table-csv ev-8.csv", 1024, 640);
    const auto rowsAll = rowsOf(readText(out() / "ev-all.csv")), rows8 = rowsOf(readText(out() / "ev-8.csv"));
    ASSERT_EQ(rowsAll.size(), 10u) << "every EV unfiltered";
    for (std::size_t i = 1; i < rowsAll.size(); ++i)
        EXPECT_LT(std::stoi(rowsAll[i - 1][0]), std::stoi(rowsAll[i][0])) << "by vertex unsorted";
    ASSERT_EQ(rows8.size(), 2u) << "the two valence-8 apexes";
    for (const auto& r : rows8) {
        ASSERT_EQ(r.size(), 12u) << "with the comparison run's columns";
        EXPECT_EQ(r[1], "8");
    }
    EXPECT_LT(std::stod(rows8[0][4]), std::stod(rows8[1][4])) << "smallest inner radius first";
    EXPECT_EQ(rows8[0][0], "9") << "sorted by the radius, not by vertex";
    // The panel shows the filtered table: the pictures differ (only) in the panel.
    int panelDiff = 0, viewDiff = 0;
    for (int y = 0; y < all.h; ++y)
        for (int x = 0; x < all.w; ++x) {
            bool d = false;
            for (int c = 0; c < 3; ++c) d = d || std::abs(int(all.at(y * all.w + x)[c]) - int(eight.at(y * all.w + x)[c])) > 8;
            if (d) ++(x < all.w / 3 ? panelDiff : viewDiff);
        }
    EXPECT_GT(panelDiff, 500) << "the table's rows";
    EXPECT_LT(viewDiff, 50) << "the 3D view is the same";

    // The same from a batch job, and a bad filter is that job's one-line error.
    {
        std::ofstream f(out() / "ev-jobs.json");
        f << R"({"output_dir": ".", "defaults": {"size": "320x240", "camera": "cam-bipyramid-far.json"},
  "jobs": [
    {"name": "ev-batch-8", "mesh": "bipyramid8.obj", "approx_level": 3, "layers": "surface,ev-panel",
     "compare_with": "evaluator=exact", "ev_table": "valence=8,sort=in-asc", "ev_table_csv": true},
    {"name": "ev-batch-bad", "mesh": "bipyramid8.obj", "ev_table": "valence=eight"}]})";
    }
    fs::remove(out() / "ev-batch-8.csv");
    const std::string cmd = "cd '" + out().string() + "' && '" + std::string(EXPLORER_BIN) +
                            "' --headless --no-cache --batch ev-jobs.json > ev-batch.out 2> ev-batch.log";
    const int rc = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(rc));
    EXPECT_EQ(WEXITSTATUS(rc), 1) << readText(out() / "ev-batch.log");
    EXPECT_NE(readText(out() / "ev-batch.log").find("'eight'"), std::string::npos) << readText(out() / "ev-batch.log");
    EXPECT_EQ(readText(out() / "ev-batch-8.csv"), readText(out() / "ev-8.csv")) << "the batch job's table is the command line's";
}

// Issue 23: translucent layers are drawn with order-independent transparency (weighted blended
// OIT, Renderer.cpp), so the picture does not depend on the order of the triangles. A translucent
// torus, seen obliquely so that its near and far sides and the hole overlap, from one file and
// from the same file with its triangles in reverse order: the two pictures are the same. Drawn
// blended in triangle order (before), the far side's triangles drawn after the near side's came
// out over it in shards, and the two orders gave different pictures.
TEST_F(ExplorerScreenshots, TranslucentSurfaceDoesNotDependOnTriangleOrder) {
    TriMesh torus = makeTorus(3, 1, 48, 24);
    writeObj((out() / "torus-order.obj").string(), torus);
    std::reverse(torus.faces.begin(), torus.faces.end());
    writeObj((out() / "torus-reversed.obj").string(), torus);
    const std::string common = "--mesh torus.obj --camera cam-torus.json --layers overlay-shaded --opacity overlay=0.45 ";
    const Image forward = render("oit-order", common + "--overlay torus-order.obj", 480, 360);
    const Image reversed = render("oit-reversed", common + "--overlay torus-reversed.obj", 480, 360);
    ASSERT_EQ(forward.pixels(), reversed.pixels());
    int shape = 0, differ = 0;
    for (int i = 0; i < forward.pixels(); ++i) {
        int d = 0, bg = 0;
        for (int c = 0; c < 3; ++c) {
            d = std::max(d, std::abs(int(forward.at(i)[c]) - int(reversed.at(i)[c])));
            bg = std::max(bg, 255 - int(forward.at(i)[c]));
        }
        if (bg > 8) ++shape;
        if (d > 3) ++differ;
    }
    ASSERT_GT(shape, forward.pixels() / 20) << "the torus is in the picture";
    EXPECT_LT(differ, shape / 1000 + 1) << differ << " of " << shape << " torus pixels depend on the triangle order";
}
