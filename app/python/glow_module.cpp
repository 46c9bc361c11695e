// The `glow` Python module (pybind11): load a preset, edit it through JSON pointers exactly as
// `glow --set` does, solve, render for N samples or S seconds, and get every film buffer as a
// numpy array and the solve as per-strand and per-node tables. Thin: every call goes to the
// engine code the command line uses (io/preset_edit.h, pipeline/stage_cache.h,
// pipeline/final_render.h, discharge/solve_profile.h), so a wedge written in Python gives the
// numbers `glow wedge` gives. docs/python.md shows it.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <tbb/global_control.h>

#include <cstring>
#include <mutex>
#include <optional>
#include <span>

#include "core/resources.h"
#include "discharge/solve_profile.h"
#include "discharge/solve_summary.h"
#include "io/preset_edit.h"
#include "pipeline/final_render.h"
#include "pipeline/stage_cache.h"
#include "render/camera.h"
#include "render/oidn_denoiser.h"

namespace py = pybind11;

namespace glow::python {

namespace {

// ---- JSON <-> Python ----------------------------------------------------------------------

py::object toPython(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null: return py::none();
    case Json::value_t::boolean: return py::bool_(j.get<bool>());
    case Json::value_t::number_integer: return py::int_(j.get<int64_t>());
    case Json::value_t::number_unsigned: return py::int_(j.get<uint64_t>());
    case Json::value_t::number_float: return py::float_(j.get<double>());
    case Json::value_t::string: return py::str(j.get<std::string>());
    case Json::value_t::array: {
      py::list list;
      for (const Json& v : j) list.append(toPython(v));
      return list;
    }
    default: {
      py::dict dict;
      for (const auto& [k, v] : j.items()) dict[py::str(k)] = toPython(v);
      return dict;
    }
  }
}

Json fromPython(const py::handle& h) {
  if (h.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(h)) return h.cast<bool>();
  if (py::isinstance<py::int_>(h)) return h.cast<int64_t>();
  if (py::isinstance<py::float_>(h)) return h.cast<double>();
  if (py::isinstance<py::str>(h)) return h.cast<std::string>();
  if (py::isinstance<py::dict>(h)) {
    Json j = Json::object();
    for (const auto& [k, v] : h.cast<py::dict>()) j[py::str(k).cast<std::string>()] = fromPython(v);
    return j;
  }
  if (py::isinstance<py::sequence>(h)) {
    Json j = Json::array();
    for (const py::handle& v : h.cast<py::sequence>()) j.push_back(fromPython(v));
    return j;
  }
  // numpy scalars and anything else that knows it is a number.
  if (py::hasattr(h, "__float__")) return h.attr("__float__")().cast<double>();
  throw GlowError("cannot store a Python " + std::string(py::str(h.get_type().attr("__name__"))) + " in a preset");
}

// ---- numpy ----------------------------------------------------------------------------------

template <class T>
py::array_t<T> image(std::span<const T> values, int width, int height) {
  const size_t n = static_cast<size_t>(width) * height;
  const size_t channels = n ? values.size() / n : 0;
  std::vector<py::ssize_t> shape = {height, width};
  if (channels > 1) shape.push_back(static_cast<py::ssize_t>(channels));
  py::array_t<T> a(shape);
  std::memcpy(a.mutable_data(), values.data(), values.size() * sizeof(T));
  return a;
}

template <class T>
py::array_t<T> column(const std::vector<T>& values) {
  py::array_t<T> a(static_cast<py::ssize_t>(values.size()));
  std::memcpy(a.mutable_data(), values.data(), values.size() * sizeof(T));
  return a;
}

// Every buffer of a film by name, as numpy arrays.
py::dict filmDict(const FilmBuffers& f, const std::vector<float>& denoised) {
  const int w = f.width, h = f.height;
  py::dict d;
  d["beauty"] = image<float>(f.beauty, w, h);
  d["albedo"] = image<float>(f.albedo, w, h);
  d["normal"] = image<float>(f.normal, w, h);
  d["depth"] = image<float>(f.depth, w, h);
  d["variance"] = image<float>(f.variance, w, h);
  d["emission"] = image<float>(f.emission, w, h);
  d["emission_variance"] = image<float>(f.emissionVariance, w, h);
  d["scattered_variance"] = image<float>(f.scatteredVariance, w, h);
  d["surface_albedo"] = image<float>(f.surfaceAlbedo, w, h);
  d["surface_normal"] = image<float>(f.surfaceNormal, w, h);
  d["surface_depth"] = image<float>(f.surfaceDepth, w, h);
  d["sample_count"] = image<uint32_t>(f.sampleCount, w, h);
  if (!denoised.empty()) d["denoised"] = image<float>(denoised, w, h);
  return d;
}

// ---- Render ---------------------------------------------------------------------------------

struct Render {
  Scene scene;  // as rendered (resolution, spp)
  FinalRender result;  // denoised too when asked (result.denoised)

  py::dict buffers() const { return filmDict(result.film, result.denoised); }
  // The files `glow render` writes, through the same functions.
  void writeExr(const std::string& path) const { writeFinalExr(path, result, scene); }
  void writePng(const std::string& path) const { writeFinalPng(path, result, scene); }
};

// ---- Solve ----------------------------------------------------------------------------------

struct Solve {
  std::shared_ptr<const SceneStages> stages;

  py::dict summary() const {
    const SolveSummary s = summarizeSolve(*stages->glow);
    const StrandDiagnostics& d = s.all;
    py::dict out;
    out["strands"] = s.strands;
    out["skipped_strands"] = s.skipped;
    out["flagged_strands"] = s.flaggedStrands;
    out["total_power"] = s.totalPower;
    out["steps"] = d.steps;
    out["substeps"] = d.substeps;
    out["rejected_steps"] = d.rejectedSteps;
    out["clamped_steps"] = d.clampedSteps;
    out["max_step_rate"] = d.maxStepRate;
    out["max_taken_rate"] = d.maxTakenRate;
    out["flags"] = describeFlags(d);
    return out;
  }

  // One row per strand.
  py::dict strands() const {
    const GlowField& field = *stages->glow;
    const StrandSet& set = *stages->strands;
    std::vector<int64_t> index, mesh, explicitIndex, steps, substeps, rejected, clampedSteps;
    std::vector<double> length, power, maxStepRate, maxTakenRate;
    std::vector<bool> clamped, saturated, unstable, stepLimit, degenerate;
    py::list integrator;
    for (size_t i = 0; i < field.strandCount(); ++i) {
      const GlowStrand& g = field.strand(i);
      const StrandDiagnostics& d = g.diagnostics;
      index.push_back(static_cast<int64_t>(i));
      mesh.push_back(set.strands[i].mesh);
      explicitIndex.push_back(set.strands[i].explicit_index);
      length.push_back(g.table.length());
      power.push_back(g.power());
      steps.push_back(d.steps);
      substeps.push_back(d.substeps);
      rejected.push_back(d.rejectedSteps);
      clampedSteps.push_back(d.clampedSteps);
      maxStepRate.push_back(d.maxStepRate);
      maxTakenRate.push_back(d.maxTakenRate);
      clamped.push_back(d.clamped);
      saturated.push_back(d.saturated);
      unstable.push_back(d.unstable);
      stepLimit.push_back(d.stepLimit);
      degenerate.push_back(g.degenerate());
      integrator.append(std::string(toString(g.solver.settings().integrator)));
    }
    auto flags = [](const std::vector<bool>& v) {
      py::array_t<bool> a(static_cast<py::ssize_t>(v.size()));
      for (size_t i = 0; i < v.size(); ++i) a.mutable_data()[i] = v[i];
      return a;
    };
    py::dict t;
    t["strand"] = column(index);
    t["mesh"] = column(mesh);
    t["explicit_index"] = column(explicitIndex);
    t["length"] = column(length);
    t["power"] = column(power);
    t["steps"] = column(steps);
    t["substeps"] = column(substeps);
    t["rejected_steps"] = column(rejected);
    t["clamped_steps"] = column(clampedSteps);
    t["max_step_rate"] = column(maxStepRate);
    t["max_taken_rate"] = column(maxTakenRate);
    t["clamped"] = flags(clamped);
    t["saturated"] = flags(saturated);
    t["unstable"] = flags(unstable);
    t["step_limit"] = flags(stepLimit);
    t["degenerate"] = flags(degenerate);
    t["integrator"] = integrator;
    return t;
  }

  // One row per strand and table node: `glow solve`'s CSV as columns.
  py::dict profile() const {
    const std::vector<SolveProfileRow> rows = solveProfile(*stages->glow);
    std::vector<int64_t> strand, mesh, node;
    std::vector<double> s, gamma, w, alpha, powerDensity, power, activeRadius;
    for (const SolveProfileRow& r : rows) {
      strand.push_back(static_cast<int64_t>(r.strand));
      mesh.push_back(stages->strands->strands[r.strand].mesh);
      node.push_back(r.node);
      s.push_back(r.s);
      gamma.push_back(r.state.gamma);
      w.push_back(std::sqrt(r.state.widthSq));
      alpha.push_back(r.state.alpha);
      powerDensity.push_back(r.state.powerDensity);
      power.push_back(r.state.power);
      activeRadius.push_back(r.state.activeRadius);
    }
    py::dict t;
    t["strand"] = column(strand);
    t["mesh"] = column(mesh);
    t["node"] = column(node);
    t["s"] = column(s);
    t["gamma"] = column(gamma);
    t["w"] = column(w);
    t["alpha"] = column(alpha);
    t["power_density"] = column(powerDensity);
    t["cumulative_power"] = column(power);
    t["active_radius"] = column(activeRadius);
    return t;
  }
};

// ---- Scene ----------------------------------------------------------------------------------

class PyScene {
 public:
  explicit PyScene(const std::optional<std::string>& path)
      : scene_(readPresetFile(path.value_or(resourcePath("default.json")))) {}

  void set(const std::string& pointer, const py::object& value) {
    const PresetEdit edit{pointer, fromPython(value)};
    scene_ = applyPresetEdit(scene_, edit, "set " + edit.text());
  }
  py::object get(const std::string& pointer) const {
    const Json preset = presetToJson(scene_);
    const Json* v = presetValueAt(preset, pointer);
    if (!v) throw py::key_error("the preset has no value at " + pointer);
    return toPython(*v);
  }
  py::object preset() const { return toPython(presetToJson(scene_)); }
  std::string text() const { return presetToText(scene_); }
  void save(const std::string& path) { scene_ = savePreset(scene_, path); }

  Solve solve() {
    const Scene scene = scene_;
    std::shared_ptr<const SceneStages> stages;
    {
      py::gil_scoped_release release;
      std::lock_guard lock(mutex_);
      stages = cache_.update(scene);
    }
    return Solve{stages};
  }

  Render render(std::optional<int64_t> spp, std::optional<double> seconds,
                std::optional<std::pair<int, int>> resolution, std::optional<std::array<int, 4>> region,
                bool denoise, std::optional<int> threads) {
    Render out;
    out.scene = scene_;
    if (resolution) {  // validated like the preset's own keys
      out.scene = applyPresetEdit(out.scene, {"/render/width", resolution->first}, "resolution");
      out.scene = applyPresetEdit(out.scene, {"/render/height", resolution->second}, "resolution");
    }
    if (spp && (*spp < 1 || *spp > (int64_t{1} << 20))) throw GlowError("spp: expected 1 to 2^20, got " + std::to_string(*spp));
    if (seconds && !(*seconds > 0.0)) throw GlowError("seconds: expected a positive number of seconds");
    FinalRenderRequest request;
    request.spp = spp ? *spp : (seconds ? (int64_t{1} << 20) : out.scene.render.spp);
    request.seconds = seconds;
    out.scene.render.spp = request.spp;
    if (region) {
      const auto [x0, y0, x1, y1] = *region;
      const int w = static_cast<int>(out.scene.render.width), h = static_cast<int>(out.scene.render.height);
      if (x0 < 0 || y0 < 0 || x1 > w || y1 > h || x0 >= x1 || y0 >= y1)
        throw GlowError("region: expected (x0, y0, x1, y1) with 0 <= x0 < x1 <= " + std::to_string(w) +
                        " and 0 <= y0 < y1 <= " + std::to_string(h));
      request.region = PixelBounds{x0, y0, x1, y1};
    }
    if (denoise) requireDenoiser(out.scene.render.denoiser);
    request.denoise = denoise;  // as glow render: a region is not denoised
    request.denoiser = out.scene.render.denoiser;
    {
      py::gil_scoped_release release;
      std::lock_guard lock(mutex_);
      std::optional<tbb::global_control> limit;
      if (threads) limit.emplace(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(*threads));
      const std::shared_ptr<const SceneStages> stages = cache_.update(out.scene);
      out.result = renderFinal(Renderer(stages->render, rendererOptions(out.scene.render)), request);
      if (!out.result.denoiseError.empty()) throw GlowError(out.result.denoiseError);
    }
    return out;
  }

  py::dict counters() const {
    const StageCounters& c = cache_.counters();
    py::dict d;
    d["mesh_loads"] = c.meshLoads;
    d["strand_builds"] = c.strandBuilds;
    d["glow_solves"] = c.glowSolves;
    d["surface_builds"] = c.surfaceBuilds;
    d["render_builds"] = c.renderBuilds;
    return d;
  }

 private:
  Scene scene_;
  StageCache cache_;  // solves and renders reuse what an edit did not change
  std::mutex mutex_;
};

}  // namespace

}  // namespace glow::python

using glow::GlowError;
using glow::python::PyScene;
using glow::python::Render;
using glow::python::Solve;

PYBIND11_MODULE(glow, m) {
  m.doc() = "Glow: look development of glow discharge. Load a preset, edit it through JSON pointers "
            "(validated like a load), solve the strands and render, with every film buffer as a numpy array.";
  py::register_exception<GlowError>(m, "GlowError", PyExc_ValueError);

  py::class_<Solve>(m, "Solve", "A solved scene: the discharge along every strand (MODEL.md sections 2-3).")
      .def_property_readonly("total_power", [](const Solve& s) { return s.stages->glow->totalPower(); },
                             "emitted power of every strand together (renderer units)")
      .def_property_readonly("summary", &Solve::summary, "the solve in one dict (what glow solve prints)")
      .def_property_readonly("strands", &Solve::strands, "one row per strand: dict of numpy columns")
      .def_property_readonly("profile", &Solve::profile,
                             "one row per strand and table node (glow solve's CSV): dict of numpy columns")
      .def_property_readonly("messages", [](const Solve& s) { return s.stages->strands->messages; },
                             "what the strand generation skipped or fell back on");

  py::class_<Render>(m, "Render", "A rendered film: every buffer before the camera's exposure.")
      .def_property_readonly("buffers", &Render::buffers,
                             "dict of numpy arrays, row-major from the top-left pixel: beauty, albedo, normal, "
                             "emission, surface_albedo, surface_normal (H x W x 3), depth, variance, "
                             "emission_variance, scattered_variance, surface_depth (H x W), sample_count (uint32), "
                             "and denoised when asked")
      .def("__getitem__", [](const Render& r, const std::string& name) {
        py::dict b = r.buffers();
        if (!b.contains(name)) throw py::key_error("no buffer named " + name);
        return py::object(b[py::str(name)]);  // an owning reference: `b` dies here
      })
      .def_property_readonly("spp", [](const Render& r) { return r.result.spp; }, "samples per pixel rendered (adaptive: their average over the frame)")
      .def_property_readonly("seconds", [](const Render& r) { return r.result.seconds; })
      .def_property_readonly("samples", [](const Render& r) { return r.result.samples; })
      .def_property_readonly("width", [](const Render& r) { return r.result.film.width; })
      .def_property_readonly("height", [](const Render& r) { return r.result.film.height; })
      .def_property_readonly("exposure_scale", [](const Render& r) { return glow::exposureScale(r.scene.camera); },
                             "2^exposure_ev: what the EXR and PNG writers multiply radiance by")
      .def("write_exr", &Render::writeExr, py::arg("path"), "the EXR glow render writes (the preset in its metadata)")
      .def("write_png", &Render::writePng, py::arg("path"), "a tone-mapped PNG (exposure, ACES fitted)");

  m.def(
      "read_exr",
      [](const std::string& path) {
        const glow::ExrFilm exr = glow::readExr(path);
        py::dict d = glow::python::filmDict(exr.film, exr.denoised);
        d["preset"] = exr.presetJson;
        return d;
      },
      py::arg("path"),
      "Read an EXR that glow wrote: its buffers by name (as Render.buffers, in the file's units: the exposure "
      "applied) and its preset text under 'preset'");

  py::class_<PyScene>(m, "Scene", "A preset: edit it, solve it, render it.")
      .def(py::init<const std::optional<std::string>&>(), py::arg("path") = py::none(),
           "Read a preset (default: the default scene)")
      .def("set", &PyScene::set, py::arg("pointer"), py::arg("value"),
           "Set the value at a JSON pointer (e.g. '/discharge/alpha0', 30), validated exactly like a load; a "
           "bad value raises GlowError naming the JSON path and the allowed range, and changes nothing")
      .def("get", &PyScene::get, py::arg("pointer"), "The value at a JSON pointer")
      .def_property_readonly("preset", &PyScene::preset, "the whole preset as a dict")
      .def("text", &PyScene::text, "the preset as glow saves it")
      .def("save", &PyScene::save, py::arg("path"), "save atomically (relative mesh paths rebased)")
      .def("solve", &PyScene::solve, "Generate the strands and solve them (reusing what earlier calls built)")
      .def("render", &PyScene::render, py::arg("spp") = py::none(), py::arg("seconds") = py::none(),
           py::arg("resolution") = py::none(), py::arg("region") = py::none(), py::arg("denoise") = false,
           py::arg("threads") = py::none(),
           "Render for spp samples per pixel (default: the preset's render.spp) or until `seconds` pass "
           "(whichever comes first); resolution=(W, H) overrides the preset's for this render, "
           "region=(x0, y0, x1, y1) renders those pixels only")
      .def_property_readonly("stage_counters", &PyScene::counters,
                             "how many times each stage has run for this scene object");
}
