#include <fmt/format.h>
#include <omp.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <array>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <thread>
#include <type_traits>
#include <utility>

#include "analysis/contact_tensors.hpp"
#include "analysis/coordination.hpp"
#include "analysis/rdf.hpp"
#include "bindings.hpp"
#include "insertion/overlap_check.hpp"
#include "run/checkpoint.hpp"
#include "run/open_run.hpp"
#include "run/run_case.hpp"
#include "run/run_folder.hpp"
#include "run/run_loop.hpp"
#include "run/thread_policy.hpp"
#include "setup/case_setup.hpp"

namespace finepack::python {
namespace {

namespace fs = std::filesystem;

// The threads OpenMP offered when the module was loaded: what a run of
// automatic thread count uses (another run's count set since must not leak
// into it).
const int available_threads = omp_get_max_threads();

// Copies an (n, 3) array of finite numbers into `to` (defined below).
void set_vectors(HotArray<Vec3>& to, const py::array_t<double, py::array::forcecast>& a,
                 const char* what);

// A run driven from Python: the case, its set-up, the simulation and the
// same RunLoop as `finepack run`, stepped in calls of run().
class PySimulation {
 public:
  PySimulation(const Case& c, int threads, std::optional<fs::path> out, bool overwrite,
               py::object progress)
      : threads_(threads) {
    OpenRun run = open_case(c.config, threads);
    adopt(run);
    // The folder last: nothing is touched when the case cannot be built.
    if (out) prepare_out_dir(*out, overwrite);
    start(std::move(out), std::move(progress), nullptr);
  }

  // Continues the checkpoint in `dir` (the newest good one); with `out`
  // (which must be `dir`) its logs are appended to, as `finepack run
  // --resume` does. A run that finished is refused, as the command line
  // leaves it: its outputs are kept.
  PySimulation(const fs::path& dir, int threads, std::optional<fs::path> out, py::object progress)
      : threads_(threads), resumed_(true) {
    if (out && !(fs::exists(*out) && fs::equivalent(*out, dir))) {
      throw py::value_error(
          "resume(path, out=...) appends to the logs of the run in `path`: out must be path or "
          "None");
    }
    Reopened opened = open_checkpoint(dir, threads);
    if (!opened.note.empty() && PyErr_WarnEx(PyExc_UserWarning, opened.note.c_str(), 1) < 0)
      throw py::error_already_set();
    if (opened.finished) {
      throw py::value_error(fmt::format(
          "the run in {} finished at step {}; nothing to resume, its outputs are kept (its final "
          "state is {}/particles.csv, a particle list a new case can start from)",
          dir.string(), opened.steps, dir.string()));
    }
    adopt(*opened.run);
    if (out) fs::remove(*out / "summary.json");  // it will describe the continued run
    start(std::move(out), std::move(progress), &*opened.run->resumed);
  }

  // Steps to `until` s, by `steps` steps, or to rest (or end_time) with
  // `settle`: exactly one of them.
  void run(std::optional<double> until, std::optional<std::uint64_t> steps, bool settle,
           const py::object& callback, std::uint64_t every, const py::object& self) {
    const int given = (until ? 1 : 0) + (steps ? 1 : 0) + (settle ? 1 : 0);
    if (given != 1)
      throw py::value_error("run() takes exactly one of until=t (s), steps=n or settle=True");
    std::uint64_t target = loop_->total_steps();
    if (until) {
      if (!std::isfinite(*until) || *until < 0.0)
        throw py::value_error("run(until=t) needs a finite time t >= 0 (s)");
      target = static_cast<std::uint64_t>(std::ceil(*until / sim_->dt() - 1e-9));
    } else if (steps) {
      target = sim_->steps() + *steps;
    }
    const bool call = !callback.is_none();
    if (call && every == 0) throw py::value_error("run(every=k) needs k >= 1");

    const Running running(*this);
    apply_threads(sim_->particles().size());
    pending_ = nullptr;
    RunLoop::Hooks hooks;
    // Python runs only with the interpreter's lock, taken back for it.
    hooks.stop = [this](std::uint64_t) {
      const py::gil_scoped_acquire gil;
      if (!pending_ && PyErr_CheckSignals() != 0) keep(py::error_already_set());
      return pending_ != nullptr;
    };
    if (call) {
      hooks.every = every;
      hooks.at_every = [this, &callback, &self](std::uint64_t) { call_python(callback, self); };
    }
    {
      const py::gil_scoped_release release;
      loop_->step_until(target, settle, hooks);
    }
    if (pending_) std::rethrow_exception(std::exchange(pending_, nullptr));
  }

  py::object write(const std::optional<fs::path>& dir, bool overwrite) {
    const fs::path to = dir ? *dir : (loop_->has_folder() ? loop_->folder() : fs::path());
    if (to.empty())
      throw py::value_error("write() needs a folder: this simulation has no out= folder");
    if (!loop_->is_folder(to)) prepare_out_dir(to, overwrite);  // another run's is refused
    return to_python(write_final_outputs(config_, prep_, sim_for_work(), *loop_, resumed_, to));
  }

  // A live edit: (key, TOML text) pairs on top of the running case.
  void set(const std::vector<std::pair<std::string, std::string>>& values) {
    std::vector<Override> set;
    for (const auto& [key, text] : values) set.push_back({key, text, "Simulation.set"});
    sim_for_work();  // not while another thread steps
    loop_->edit(set, "Simulation.set");
  }

  // Spheres joining the run: checked as a particle list's are (inside the
  // box, above the floor, not overlapping any sphere beyond the case's
  // insertion.overlap_tolerance), their radii within the case's sizes (the
  // time step and cut-off were set for them), each of a material by name.
  void add(const py::array_t<double, py::array::forcecast>& x,
           const py::array_t<double, py::array::forcecast>& r,
           const py::array_t<double, py::array::forcecast>& v,
           const py::array_t<double, py::array::forcecast>& w,
           const py::array_t<std::int64_t, py::array::forcecast>& ids,
           const std::vector<std::string>& materials) {
    Simulation& s = sim_for_work();
    const auto n = static_cast<std::size_t>(r.shape(0));
    HotArray<Vec3> xs(n), vs(n), ws(n);
    set_vectors(xs, x, "positions");
    set_vectors(vs, v, "velocities");
    set_vectors(ws, w, "angular_velocities");
    const std::vector<std::string> names = material_names(config_);
    const Particles& p = s.particles();
    const Domain& d = s.domain();
    const double tol = config_.insertion.overlap_tolerance;
    std::set<std::int64_t> taken(p.user_id.begin(), p.user_id.end());
    Particles more;
    for (std::size_t k = 0; k < n; ++k) {
      const auto row = [k](const std::string& why) {
        return py::value_error(fmt::format("add_particles: row {}: {}", k, why));
      };
      const double rk = r.at(k);
      const std::int64_t id = ids.at(k);
      check_size(rk, fmt::format("add_particles: row {}: ", k));
      if (!taken.insert(id).second) throw row(fmt::format("id {} is taken", id));
      if (xs[k].x < 0.0 || xs[k].x >= d.lx || xs[k].y < 0.0 || xs[k].y >= d.ly)
        throw row(
            fmt::format("({:.4g}, {:.4g}) m lies outside the periodic box", xs[k].x, xs[k].y));
      if (find_floor_penetration({&xs[k], 1}, {&rk, 1}, d, tol))
        throw row("it reaches below the floor");
      std::uint16_t m = 0;
      if (!materials.empty()) {
        const auto at = std::find(names.begin(), names.end(), materials.at(k));
        if (at == names.end()) throw row(fmt::format("no material named '{}'", materials.at(k)));
        m = static_cast<std::uint16_t>(at - names.begin());
      }
      const auto overlaps = [&](const Vec3& y, double ry) {
        const double gap = norm(d.minimum_image(xs[k] - y)) - rk - ry;
        return gap < -tol * (rk + ry);
      };
      for (std::size_t i = 0; i < p.size(); ++i)
        if (overlaps(p.position[i], p.radius[i]))
          throw row(fmt::format("it overlaps sphere {}", p.user_id[i]));
      for (std::size_t i = 0; i < more.size(); ++i)
        if (overlaps(more.position[i], more.radius[i]))
          throw row(fmt::format("it overlaps row {}", i));
      more.add(rk, s.force_settings().materials.materials[m].density, xs[k], vs[k], ws[k], id, m);
    }
    try {
      s.add(more);
    } catch (const std::invalid_argument& e) {
      throw py::value_error(e.what());
    }
  }

  void checkpoint(const fs::path& dir) {
    sim();  // not while another thread steps
    fs::create_directories(dir);
    loop_->save(dir);
  }

  // The simulation, for a call that reads or changes it: refused while
  // another thread steps it (the callbacks of run() run between its
  // stretches, on the stepping thread, and may).
  Simulation& sim() {
    if (stepping_ && std::this_thread::get_id() != stepping_thread_)
      throw std::runtime_error("the simulation is stepping in another thread; wait for its run()");
    return *sim_;
  }
  // The same, with the run's thread count for the work it does.
  Simulation& sim_for_work() {
    Simulation& s = sim();
    apply_threads(s.particles().size());
    return s;
  }
  const CaseConfig& config() const { return config_; }
  // Refuses a radius outside the case's sizes, for which its time step and
  // cut-off were set (`what` names the call).
  void check_size(double r, const std::string& what) const {
    if (r >= prep_.r_min * (1.0 - 1e-12) && r <= prep_.r_max * (1.0 + 1e-12)) return;
    throw py::value_error(fmt::format(
        "{}radius {:.4g} m is outside the case's sizes, {:.4g} .. {:.4g} m (the time step and "
        "the cut-off were set for them)",
        what, r, prep_.r_min, prep_.r_max));
  }
  bool settled() const { return loop_->settled(); }
  double wall_time() const { return loop_->wall_time(); }

 private:
  // The opened run's case, set-up and simulation, kept here.
  void adopt(OpenRun& run) {
    config_ = std::move(run.config);
    prep_ = std::move(run.prep);
    sim_ = std::move(run.sim);
    apply_threads(sim_->particles().size());  // and says so when they outnumber the cores
  }

  void start(std::optional<fs::path> out, py::object progress, const Checkpoint* resume) {
    RunLoop::Options o;
    if (out) o.dir = *out;
    o.progress =
        !progress.is_none() && !(py::isinstance<py::bool_>(progress) && !progress.cast<bool>());
    if (o.progress && !py::isinstance<py::bool_>(progress)) {
      progress_ = std::move(progress);
      o.progress_sink = [this](const std::string& line) { call_python(progress_, line); };
    }
    loop_ = std::make_unique<RunLoop>(config_, prep_, *sim_, std::move(o), resume);
  }

  // Marks a run() for its duration; a second one, from a callback or
  // another thread, is refused.
  class Running {
   public:
    explicit Running(PySimulation& s) : s_(s) {
      if (s_.stepping_) throw std::runtime_error("run() is already running for this simulation");
      s_.stepping_ = true;
      s_.stepping_thread_ = std::this_thread::get_id();
    }
    ~Running() { s_.stepping_ = false; }
    Running(const Running&) = delete;
    Running& operator=(const Running&) = delete;

   private:
    PySimulation& s_;
  };

  void apply_threads(std::size_t n) const {
    const int threads = run_threads(config_, threads_, n, available_threads);
    omp_set_num_threads(threads);
    if (const std::string warning = oversubscription_warning(1, threads, machine_cores());
        !warning.empty()) {
      py::module_::import("warnings")
          .attr("warn")(warning, py::module_::import("builtins").attr("RuntimeWarning"), 2);
    }
  }

  // Calls f(args) from the stepping, with the interpreter's lock taken back
  // for it; after an exception, no more calls.
  template <class Arg>
  void call_python(const py::object& f, const Arg& arg) {
    const py::gil_scoped_acquire gil;
    if (pending_) return;
    try {
      f(arg);
    } catch (py::error_already_set& e) {
      keep(std::move(e));
    }
  }

  // The first Python exception of a run() call, raised when it returns.
  void keep(py::error_already_set&& e) {
    if (!pending_) pending_ = std::make_exception_ptr(std::move(e));
  }

  CaseConfig config_;
  PreparedCase prep_;
  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<RunLoop> loop_;
  int threads_ = 0;
  bool resumed_ = false;
  bool stepping_ = false;
  std::thread::id stepping_thread_;
  py::object progress_;
  std::exception_ptr pending_;
};

// A read-only numpy view of n values (an (n, 3) array for vectors), owned
// by the simulation object `base`: no copy.
template <class T>
py::array view(const T* data, std::size_t n, const py::object& base) {
  py::array a;
  if constexpr (std::is_same_v<T, Vec3>) {
    static_assert(sizeof(Vec3) == 3 * sizeof(double));
    a = py::array_t<double>({n, std::size_t{3}}, {sizeof(Vec3), sizeof(double)},
                            reinterpret_cast<const double*>(data), base);
  } else {
    a = py::array_t<T>({n}, {sizeof(T)}, data, base);
  }
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

// The property getter of a view of one of the particle arrays.
template <class Array>
auto view_of(Array Particles::*member) {
  return [member](const py::object& self) {
    const Particles& p = self.cast<PySimulation&>().sim().particles();
    return view((p.*member).data(), p.size(), self);
  };
}

// Copies an (n, 3) array of finite numbers into `to`.
void set_vectors(HotArray<Vec3>& to, const py::array_t<double, py::array::forcecast>& a,
                 const char* what) {
  if (a.ndim() != 2 || a.shape(1) != 3 || static_cast<std::size_t>(a.shape(0)) != to.size()) {
    throw py::value_error(std::string(what) + " must be an array of shape (" +
                          std::to_string(to.size()) + ", 3)");
  }
  const auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < r.shape(0); ++i) {
    for (py::ssize_t k = 0; k < 3; ++k) {
      if (!std::isfinite(r(i, k))) {
        throw py::value_error(std::string(what) + ": row " + std::to_string(i) + " is not finite");
      }
    }
  }
  for (py::ssize_t i = 0; i < r.shape(0); ++i) to[i] = {r(i, 0), r(i, 1), r(i, 2)};
}

// An (n, 3) array of finite numbers as vectors.
std::vector<Vec3> vectors(const py::array_t<double, py::array::forcecast>& a, std::size_t n,
                          const char* what) {
  HotArray<Vec3> v(n);
  set_vectors(v, a, what);
  return {v.begin(), v.end()};
}

// An (n, 3) copy of vectors, or None for none.
py::object copy_of(const std::vector<Vec3>& v) {
  if (v.empty()) return py::none();
  py::array_t<double> a({v.size(), std::size_t{3}});
  std::memcpy(a.mutable_data(), v.data(), v.size() * sizeof(Vec3));
  return a;
}

// A 3 x 3 numpy array of a tensor.
py::array_t<double> matrix(const Tensor3& t) {
  py::array_t<double> a({3, 3});
  auto m = a.mutable_unchecked<2>();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = t[r][c];
  return a;
}

// The stress and fabric tensors of the current state, in `volume` (m^3;
// none: the paper's box, lx ly h_top).
ContactTensors tensors(Simulation& sim, std::optional<double> volume) {
  const Particles& p = sim.particles();
  double top = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, p.position[i].z + p.radius[i]);
  const double v = volume ? *volume : sim.domain().lx * sim.domain().ly * top;
  if (!(v > 0.0) || !std::isfinite(v)) throw py::value_error("volume must be finite and > 0 (m^3)");
  return contact_tensors(
      p, sim.domain(), [&sim](const PairVisitor& f) { sim.for_each_pair(f); }, v);
}

// The pair records as columns: ids (j = -1 for the floor), overlap (m),
// forces on i (N), whether in contact ("touching": overlapping, or held past touching by a JKR
// contact).
py::dict contacts(Simulation& sim) {
  const std::vector<PairRecord> records = sim.pair_records();
  const Particles& p = sim.particles();
  const auto n = static_cast<py::ssize_t>(records.size());
  py::array_t<std::int64_t> i({n}), j({n});
  py::array_t<double> overlap({n}), fn({n, py::ssize_t{3}}), ft({n, py::ssize_t{3}}),
      fv({n, py::ssize_t{3}});
  py::array_t<bool> contact({n});
  auto I = i.mutable_unchecked<1>(), J = j.mutable_unchecked<1>();
  auto O = overlap.mutable_unchecked<1>();
  auto N = fn.mutable_unchecked<2>(), T = ft.mutable_unchecked<2>(), V = fv.mutable_unchecked<2>();
  auto C = contact.mutable_unchecked<1>();
  for (py::ssize_t k = 0; k < n; ++k) {
    const PairRecord& r = records[k];
    I(k) = p.user_id[r.i];
    J(k) = r.with_wall() ? -1 - static_cast<std::int64_t>(r.wall_index()) : p.user_id[r.j];
    O(k) = r.overlap;
    for (int d = 0; d < 3; ++d) {
      N(k, d) = (&r.normal_force.x)[d];
      T(k, d) = (&r.tangential_force.x)[d];
      V(k, d) = (&r.vdw_force.x)[d];
    }
    C(k) = r.contact;
  }
  py::dict d;
  d["i"] = i;
  d["j"] = j;
  d["overlap"] = overlap;
  d["normal_force"] = fn;
  d["tangential_force"] = ft;
  d["vdw_force"] = fv;
  d["touching"] = contact;
  return d;
}

}  // namespace

void bind_simulation(py::module_& m) {
  using Self = PySimulation;
  py::class_<Self>(m, "_Simulation")
      .def(py::init<const Case&, int, std::optional<fs::path>, bool, py::object>(), py::arg("case"),
           py::arg("threads") = 0, py::arg("out") = py::none(), py::arg("overwrite") = false,
           py::arg("progress") = false)
      .def(py::init<const fs::path&, int, std::optional<fs::path>, py::object>(),
           py::arg("checkpoint"), py::arg("threads") = 0, py::arg("out") = py::none(),
           py::arg("progress") = false)
      .def(
          "_run",
          [](py::object self, std::optional<double> until, std::optional<std::uint64_t> steps,
             bool settle, py::object callback, std::uint64_t every) {
            self.cast<Self&>().run(until, steps, settle, callback, every, self);
            return self;
          },
          py::arg("until"), py::arg("steps"), py::arg("settle"), py::arg("callback"),
          py::arg("every"))
      .def("_write", &Self::write, py::arg("dir"), py::arg("overwrite"))
      .def("_set", &Self::set, py::arg("values"))
      .def("checkpoint", &Self::checkpoint, py::arg("path"),
           "Writes a checkpoint of the current state into the folder `path`.")
      .def_property_readonly(
          "steps", [](Self& s) { return s.sim().steps(); }, "Steps taken since the start (int).")
      .def_property_readonly(
          "time", [](Self& s) { return s.sim().time(); }, "Simulated time, steps x dt (s).")
      .def_property_readonly(
          "dt", [](Self& s) { return s.sim().dt(); }, "The time step (s).")
      .def_property_readonly("settled", &Self::settled,
                             "Whether the last run() ended at rest (the case's rest criterion).")
      .def_property_readonly(
          "rebuilds", [](Self& s) { return s.sim().rebuilds(); },
          "Neighbour-list rebuilds so far (int); the rows re-order at each.")
      .def_property_readonly("wall_time", &Self::wall_time,
                             "Wall-clock time spent stepping, earlier runs of a resumed one "
                             "included (s).")
      .def_property_readonly(
          "box", [](Self& s) { return py::make_tuple(s.sim().domain().lx, s.sim().domain().ly); },
          "The periodic box (lx, ly) (m).")
      .def(
          "__len__", [](Self& s) { return s.sim().particles().size(); }, "The number of spheres.")
      .def_property_readonly("positions", view_of(&Particles::position),
                             "Sphere centres, (n, 3) m, a read-only view in the rows' order "
                             "(x, y wrapped into the box); see ids.")
      .def_property_readonly("velocities", view_of(&Particles::velocity),
                             "Velocities, (n, 3) m/s, a read-only view in the rows' order.")
      .def_property_readonly("angular_velocities", view_of(&Particles::omega),
                             "Angular velocities, (n, 3) rad/s, a read-only view in the rows' "
                             "order.")
      .def_property_readonly("forces", view_of(&Particles::force),
                             "Total force on each sphere at the last evaluation, (n, 3) N, a "
                             "read-only view in the rows' order.")
      .def_property_readonly("radii", view_of(&Particles::radius),
                             "Radii, (n,) m, a read-only view in the rows' order.")
      .def_property_readonly("ids", view_of(&Particles::user_id),
                             "Each row's sphere id, (n,) int64: the rows re-order at neighbour "
                             "rebuilds, the ids stay with their spheres.")
      .def(
          "set_velocities",
          [](Self& s, const py::array_t<double, py::array::forcecast>& a) {
            set_vectors(s.sim().particles_mutable().velocity, a, "velocities");
          },
          py::arg("velocities"),
          "Replaces every sphere's velocity: an (n, 3) array in m/s, in the rows' order.")
      .def(
          "set_angular_velocities",
          [](Self& s, const py::array_t<double, py::array::forcecast>& a) {
            set_vectors(s.sim().particles_mutable().omega, a, "angular velocities");
          },
          py::arg("angular_velocities"),
          "Replaces every sphere's angular velocity: an (n, 3) array in rad/s, in the rows' "
          "order.")
      .def(
          "_set_external",
          [](Self& s, const py::object& force, const py::object& torque) {
            Simulation& sim = s.sim_for_work();
            const std::size_t n = sim.particles().size();
            if (force.is_none()) {
              sim.set_external({}, {});
              return;
            }
            std::vector<Vec3> f = vectors(force, n, "external forces");
            std::vector<Vec3> t =
                torque.is_none() ? std::vector<Vec3>(n) : vectors(torque, n, "external torques");
            sim.set_external(std::move(f), std::move(t));
          },
          py::arg("forces"), py::arg("torques"))
      .def_property_readonly(
          "external_forces", [](Self& s) { return copy_of(s.sim().particles().external_force); },
          "The external forces set by set_external_force, (n, 3) N in the rows' order (a "
          "copy), or None.")
      .def_property_readonly(
          "external_torques", [](Self& s) { return copy_of(s.sim().particles().external_torque); },
          "The external torques set by set_external_force, (n, 3) N m in the "
          "rows' order (a copy), or None.")
      .def("_contacts", [](Self& s) { return contacts(s.sim_for_work()); })
      .def(
          "_drive_wall",
          [](Self& s, std::size_t w, const std::array<double, 3>& v) {
            if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
              throw py::value_error("drive_wall: the velocity must be finite (m/s)");
            s.sim_for_work().drive_wall(w, {v[0], v[1], v[2]});
          },
          py::arg("wall"), py::arg("velocity"))
      .def_property_readonly(
          "walls",
          [](Self& s) {
            Simulation& sim = s.sim();
            py::list out;
            const std::vector<Wall>& walls = sim.force_settings().walls;
            for (std::size_t w = 0; w < walls.size(); ++w) {
              const PlacedWall at = place(walls[w], sim.time());
              py::dict d;
              d["name"] = walls[w].name;
              d["type"] = wall_type(walls[w]);
              d["point"] = py::make_tuple(at.origin.x, at.origin.y, at.origin.z);
              d["velocity"] = py::make_tuple(at.velocity.x, at.velocity.y, at.velocity.z);
              d["driven_velocity"] =
                  py::make_tuple(walls[w].motion.drive.velocity.x, walls[w].motion.drive.velocity.y,
                                 walls[w].motion.drive.velocity.z);
              out.append(d);
            }
            return out;
          },
          "The [[walls]] (the floor not among them) as they are now, a list of dicts: name, "
          "type, point (m, its reference point now), velocity (m/s, its translation now, "
          "every motion included) and driven_velocity (m/s, what drive_wall set).")
      .def("_add", &Self::add, py::arg("positions"), py::arg("radii"), py::arg("velocities"),
           py::arg("angular_velocities"), py::arg("ids"), py::arg("materials"))
      .def(
          "_remove",
          [](Self& s, const std::vector<std::uint32_t>& rows) {
            Simulation& sim = s.sim_for_work();
            std::vector<std::uint8_t> gone(sim.particles().size(), 0);
            for (const std::uint32_t k : rows) gone.at(k) = 1;
            sim.remove(gone);
          },
          py::arg("rows"))
      .def(
          "_move",
          [](Self& s, const std::vector<std::uint32_t>& rows,
             const py::array_t<double, py::array::forcecast>& to) {
            Simulation& sim = s.sim_for_work();
            HotArray<Vec3> xs(rows.size());
            set_vectors(xs, to, "positions");
            sim.move(rows, {xs.begin(), xs.end()});
          },
          py::arg("rows"), py::arg("positions"))
      .def(
          "_resize",
          [](Self& s, const std::vector<std::uint32_t>& rows, const std::vector<double>& radii) {
            for (const double r : radii) s.check_size(r, "set_radii: ");
            s.sim_for_work().resize(rows, radii);
          },
          py::arg("rows"), py::arg("radii"))
      .def("_image_counts",
           [](Self& s) -> py::object {
             const std::vector<std::array<std::int32_t, 2>> n = s.sim().image_counts();
             if (n.empty() && s.sim().particles().size() > 0) return py::none();
             py::array_t<std::int32_t> a({n.size(), std::size_t{2}});
             std::memcpy(a.mutable_data(), n.data(), n.size() * sizeof(n[0]));
             return a;
           })
      .def(
          "stress",
          [](Self& s, std::optional<double> volume) {
            return matrix(tensors(s.sim_for_work(), volume).stress);
          },
          py::arg("volume") = py::none(),
          "The bed's stress tensor from its interactions (Love-Weber), a (3, 3) array in Pa, "
          "compression positive: sigma_ab = -(1/V) sum over spheres and their interactions "
          "(contacts, friction, Hamaker; walls at their nearest point) of (x_c - x_p)_a f_b. "
          "volume: V in m^3 (default: the paper's box, lx ly times the top of the highest "
          "sphere). At rest on the floor sigma_zz V = sum of m g z.")
      .def(
          "fabric", [](Self& s) { return matrix(tensors(s.sim_for_work(), std::nullopt).fabric); },
          "The fabric tensor of the touching sphere pairs, a (3, 3) array: the mean of n n "
          "over them, n the unit branch vector (trace 1; 1/3 on the diagonal when "
          "isotropic). Wall contacts are not in it.")
      .def(
          "coordination",
          [](Self& s) {
            Simulation& sim = s.sim_for_work();
            const std::vector<int> z = coordination_numbers(sim.particles(), sim.domain());
            py::array_t<std::int64_t> a(static_cast<py::ssize_t>(z.size()));
            auto m = a.mutable_unchecked<1>();
            for (std::size_t i = 0; i < z.size(); ++i) m(static_cast<py::ssize_t>(i)) = z[i];
            return a;
          },
          "Each sphere's coordination number, (n,) in the rows' order, by the paper's rule: "
          "the spheres whose centres lie within 1.01 (d_i + d_j) / 2 (measure()'s "
          "coordination_number is their mean). It counts near neighbours by distance, so it "
          "is not contacts()'s count of touching pairs: a gap below 1 % of the mean "
          "diameter counts, a JKR contact held in tension beyond it does not.")
      .def(
          "rdf",
          [](Self& s, std::optional<double> r_max, std::optional<double> bin) {
            Simulation& sim = s.sim_for_work();
            const Particles& p = sim.particles();
            const double unit = rdf_length_unit(p);
            const double half_box = rdf_largest_range(sim.domain(), unit);
            const double most =
                r_max ? *r_max / unit : std::min(s.config().output.rdf_max, half_box);
            const double width = bin ? *bin / unit : s.config().output.rdf_bin;
            if (!(most > 0.0) || !(width > 0.0) || most > half_box)
              throw py::value_error(
                  fmt::format("rdf(r_max, bin): both > 0 (m), r_max at most half the box, {:.4g} m",
                              half_box * unit));
            const Rdf rdf = radial_distribution(p, sim.domain(), unit, most, width);
            py::dict d;
            d["r"] = py::array_t<double>(rdf.r.size(), rdf.r.data());
            d["g"] = py::array_t<double>(rdf.g.size(), rdf.g.data());
            d["length_unit"] = unit;
            return d;
          },
          py::arg("r_max") = py::none(), py::arg("bin") = py::none(),
          "The radial distribution function g(r) of the current state, with the slab "
          "correction of rdf.csv (docs/PHYSICS.md section 8): a dict of r (m, the bins' "
          "centres), g, and length_unit (m: the diameter of a monosized bed, the smallest "
          "radius otherwise). r_max, bin: m (default: the case's output.rdf_max and rdf_bin, "
          "in length units).")
      .def(
          "energy",
          [](Self& s) {
            const Energy e = s.sim().energy();
            py::dict d;
            d["kinetic_translational"] = e.kinetic_translational;
            d["kinetic_rotational"] = e.kinetic_rotational;
            d["potential_gravity"] = e.potential_gravity;
            d["max_speed"] = e.max_speed;
            return d;
          },
          "The energies of the current state: kinetic_translational, kinetic_rotational (J), "
          "potential_gravity (J, sum of m g z) and max_speed (m/s).")
      .def(
          "wall_loads",
          [](Self& s) {
            // Per wall, the floor first where there is one: name, the
            // spheres' force on it (N), its torque about its point (N m)
            // and that point now (m), as walls.csv has them.
            const std::vector<WallLoad> loads = s.sim_for_work().wall_loads();
            const auto vec = [](const Vec3& v) {
              py::array_t<double> a(3);
              auto m = a.mutable_unchecked<1>();
              m(0) = v.x, m(1) = v.y, m(2) = v.z;
              return a;
            };
            py::list out;
            for (std::size_t w = 0; w < loads.size(); ++w) {
              if (w == 0 && !s.config().domain.floor) continue;
              py::dict d;
              d["name"] = w == 0 ? std::string("floor") : s.config().walls[w - 1].wall.name;
              d["force"] = vec(loads[w].force);
              d["torque"] = vec(loads[w].torque);
              d["point"] = vec(loads[w].origin);
              out.append(d);
            }
            return out;
          },
          "Per wall (the floor first, where there is one), a dict: name, force (N, the "
          "spheres' on it), torque (N m, about point), point (m, where the wall is now).")
      .def(
          "measure",
          [](Self& s) {
            Simulation& sim = s.sim_for_work();
            const PairSource pairs = [&sim](const PairVisitor& visit) { sim.for_each_pair(visit); };
            return to_python(analyze_state(sim.particles(), sim.domain(), &pairs, s.config(), {}));
          },
          "What summary.json reports of the current state (porosity, coordination, ...), as a "
          "dict; docs/OUTPUTS.md gives each key's unit.");
}

}  // namespace finepack::python
