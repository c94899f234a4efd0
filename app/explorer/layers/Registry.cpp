// The explorer's layer registry: ONE line per layer. Its order is the panel's layer list,
// the order of --layers names in messages, and the draw order within each DrawPass.
// Adding a layer: a new file in layers/ defining `std::unique_ptr<Layer> makeXLayer(const
// LayerSpec&)`, one line here, and the file in app/explorer/CMakeLists.txt.
//
// "visible" and "opacity" are the first look, the explorer opened without --layers: the inner
// MA seen through a translucent surface. --layers switches the named layers on at their
// "listed" opacity (the surface opaque), so that a command line shows what it names.
#include "layers/Layer.h"

namespace explorer {

//        factory                  --layers key     panel label                  visible  colour                    opacity listed
#define EXPLORER_LAYER_TABLE(X)                                                                                                 \
    X(makeControlLayer,         "control",       "Control mesh (wire)",       false, (0.15f, 0.15f, 0.18f), 1.0f,   1.0f)  \
    X(makeExtraordinaryLayer,   "extraordinary", "Extraordinary vertices",    false, (1.0f, 0.5f, 0.1f),    1.0f,   1.0f)  \
    X(makeSurfaceLayer,         "surface",       "Limit surface",             true,  (0.72f, 0.76f, 0.82f), 0.35f,  1.0f)  \
    X(makeTessWireLayer,        "tess-wire",     "Tessellation wireframe",    false, (0.25f, 0.25f, 0.3f),  0.6f,   0.6f)  \
    X(makeGregoryLayer,         "gregory",       "Gregory cap footprint",     false, (0.0f, 0.9f, 0.35f),   1.0f,   1.0f)  \
    X(makeInnerMedialAxisLayer, "ma-inner",      "Inner medial axis",         true,  (0.86f, 0.22f, 0.18f), 1.0f,   1.0f)  \
    X(makeOuterMedialAxisLayer, "ma-outer",      "Outer medial axis",         false, (0.18f, 0.42f, 0.92f), 1.0f,   1.0f)  \
    X(makeMedialMeshLayer,      "medial-mesh",   "Medial mesh (clean)",       false, (0.86f, 0.55f, 0.2f),  1.0f,   1.0f)  \
    X(makeBallsLayer,           "balls",         "Medial balls (union)",      false, (0.58f, 0.40f, 0.86f), 1.0f,   1.0f)  \
    X(makeEpsLayer,             "eps",           "eps-sampled mesh (depth)",  false, (0.9f, 0.9f, 0.9f),    1.0f,   1.0f)  \
    X(makeOverlayLayer,         "overlay",       "Mesh file (overlay)",       false, (0.93f, 0.72f, 0.45f), 1.0f,   1.0f)  \
    X(makeSliceLayer,           "slice-3d",      "Slice in 3D (lines)",       false, (1.0f, 1.0f, 1.0f),    1.0f,   1.0f)  \
    X(makeSpheresLayer,         "spheres",       "Medial spheres (pick)",     true,  (1.0f, 1.0f, 1.0f),    0.35f,  0.35f)  \
    X(makeGrowthLayer,          "growth",        "Sphere growth (replay)",    false, (0.15f, 0.78f, 0.35f), 0.3f,   0.3f)   \
    X(makeEpsReplayLayer,       "eps-replay",    "eps recursion (replay)",    false, (0.95f, 0.55f, 0.1f),  0.3f,   0.3f)

#define EXPLORER_DECLARE_LAYER(factory, ...) std::unique_ptr<Layer> factory(const LayerSpec&);
EXPLORER_LAYER_TABLE(EXPLORER_DECLARE_LAYER)

std::vector<std::unique_ptr<Layer>> createLayers() {
    std::vector<std::unique_ptr<Layer>> layers;
#define EXPLORER_CREATE_LAYER(factory, key, label, visible, rgb, opacity, listedOpacity) \
    layers.push_back(factory(LayerSpec{key, label, visible, glm::vec3 rgb, opacity, listedOpacity}));
    EXPLORER_LAYER_TABLE(EXPLORER_CREATE_LAYER)
    return layers;
}

}  // namespace explorer
