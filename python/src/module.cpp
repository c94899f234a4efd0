// The Python module `medialoop`: exception translation and the module's help text; the
// classes and functions are bound in mesh_bindings.cpp, surface_bindings.cpp,
// axis_bindings.cpp and sampling_bindings.cpp.
#include "bindings.h"

namespace py = pybind11;

PYBIND11_MODULE(medialoop, m) {
    using namespace medialoop;
    m.doc() = R"doc(medialoop: medial axis, local feature size and eps-sampling of Loop subdivision limit surfaces.

The same computations as the `medialoop` command line, on NumPy arrays (float64, C order in and
out; results are read-only views where the data already has that layout):

  load_mesh(path) / ControlMesh(V, F)   read or wrap a control mesh; m.validate(), m.extraordinary
  LimitSurface(m, evaluator)            evaluate(face, u, v), tessellate(level)   (`medialoop tessellate`)
  medial_axis(m, level=4, ...)          inner/outer spheres and MA soups, ax.lfs(points)   (`medialoop axis`)
  eps_sample(m, eps=0.5, ...)           eps-sample points, triangles, depth, summary   (`medialoop sample`)
  remesh(m, eps=0.5, ...)               lfs-aware restricted-Delaunay remesh   (`medialoop remesh`)

Bad input raises ValueError with core's one-line message (the CLI's "medialoop: error: ..."
line). Long calls release the GIL; progress=callable(stage, fraction) is called as stages
advance (from the computing threads, with the GIL held), and Ctrl-C or an exception raised by
the callback stops the running stage and is re-raised. threads=N limits the worker threads
(0: all cores), like `medialoop -j N`.

    import medialoop
    m = medialoop.load_mesh("assets/hand480.off")
    ax = medialoop.medial_axis(m, level=4)
    print(ax.inner.radii.max(), ax.lfs(ax.feet).min())
)doc";
    m.attr("__version__") = MEDIALOOP_VERSION;

    // Core's exceptions: bad input -> ValueError, a cancelled stage -> KeyboardInterrupt (when
    // no Python exception is behind it; Run re-raises that one itself).
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const InputError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const Cancelled& e) {
            PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
        }
    });

    python::bindMesh(m);
    python::bindSurface(m);
    python::bindAxis(m);
    python::bindMedialMesh(m);
    python::bindSampling(m);
}
