// infosched.Scheduler: the live loop `infosched serve` runs
// (app/live_loop.hpp), driven by calls instead of JSON Lines. The GIL is
// released while it updates the tracker or decides.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>

#include "bindings.hpp"
#include "infosched/app/live_loop.hpp"

namespace py = pybind11;

namespace infosched::python {

namespace {

Vector2 pair_of(const std::vector<double>& v, const char* what) {
  if (v.size() != 2) throw ParameterError(std::string(what) + " must be [x, y]");
  return {v[0], v[1]};
}

// The loaded config first, so it outlives the loop that reads it.
class PyScheduler {
 public:
  PyScheduler(const std::string& config, const std::string& policy, std::uint64_t realisation, double reorder_window_s)
      : experiment_(std::make_unique<app::LoadedExperiment>(config)),
        loop_(*experiment_, app::LiveLoopOptions{policy, realisation, reorder_window_s}) {}

  void measurement(double time_s, const std::string& platform, const std::string& sensor,
                   const std::vector<double>& value, const std::vector<double>& setting,
                   const std::optional<std::vector<double>>& position) {
    app::MeasurementInput in;
    in.time_s = time_s;
    in.platform = platform;
    in.sensor = sensor;
    in.value = value;
    in.setting = setting;
    if (position) in.position = pair_of(*position, "position");
    py::gil_scoped_release released;
    loop_.measurement(in);
  }

  void platform(double time_s, const std::string& name, const std::vector<double>& position,
                const std::vector<double>& velocity) {
    app::TelemetryInput in;
    in.time_s = time_s;
    in.platform = name;
    in.position = pair_of(position, "position");
    in.velocity = pair_of(velocity, "velocity");
    py::gil_scoped_release released;
    loop_.platform(in);
  }

  py::dict decide(double time_s) {
    app::LiveDecision d;
    {
      py::gil_scoped_release released;
      d = loop_.decide(time_s);
    }
    py::list actions;
    for (const auto& a : d.actions) {
      actions.append(py::dict(py::arg("platform") = a.platform, py::arg("sensor") = a.sensor,
                              py::arg("setting") = a.setting,
                              py::arg("velocity") = std::vector<double>{a.velocity.x(), a.velocity.y()}));
    }
    return py::dict(py::arg("time_s") = d.time_s, py::arg("actions") = actions, py::arg("latency_us") = d.latency_us,
                    py::arg("stand_off_corrections") = d.stand_off_corrections, py::arg("budget_cut") = d.budget_cut);
  }

  py::list tracks(double time_s) {
    std::vector<TrackEstimate> estimates;
    {
      py::gil_scoped_release released;
      estimates = loop_.tracks(time_s);
    }
    py::list out;
    for (const TrackEstimate& e : estimates) {
      std::vector<double> mean(e.mean.data(), e.mean.data() + kStateDim);
      std::vector<std::vector<double>> covariance(kStateDim, std::vector<double>(kStateDim));
      for (int i = 0; i < kStateDim; ++i)
        for (int j = 0; j < kStateDim; ++j) covariance[i][j] = e.covariance(i, j);
      out.append(py::dict(py::arg("id") = e.id, py::arg("mean") = mean, py::arg("covariance") = covariance,
                          py::arg("existence") = e.existence));
    }
    return out;
  }

  std::string handle(const std::string& line, std::size_t line_number) { return loop_.handle(line, line_number); }
  const std::string& policy() const { return loop_.policy_name(); }

 private:
  std::unique_ptr<app::LoadedExperiment> experiment_;
  app::LiveLoop loop_;
};

}  // namespace

void bind_scheduler(py::module_& m) {
  py::class_<PyScheduler>(m, "Scheduler",
                          "A live loop of a config's tracker and one of its policies, as `infosched serve`:\n"
                          "measurements and telemetry in, each platform's next action out (docs/serve.md).")
      .def(py::init<const std::string&, const std::string&, std::uint64_t, double>(), py::arg("config"),
           py::arg("policy") = "", py::arg("realisation") = 0, py::arg("reorder_window_s") = 0.0,
           "policy: the config's first when empty; realisation keys the decisions' random stream as\n"
           "that realisation of a run; reorder_window_s: how late a measurement may come.")
      .def("measurement", &PyScheduler::measurement, py::arg("time_s"), py::arg("platform"), py::arg("sensor"),
           py::arg("value"), py::arg("setting") = std::vector<double>{}, py::arg("position") = py::none(),
           "A detection or false alarm. Raises infosched.Error for a bad one (nothing is changed).")
      .def("platform", &PyScheduler::platform, py::arg("time_s"), py::arg("name"), py::arg("position"),
           py::arg("velocity"), "Telemetry: where the platform is and how it flies on.")
      .def("decide", &PyScheduler::decide, py::arg("time_s"),
           "Each platform's next action: {time_s, actions: [{platform, sensor, setting, velocity}], latency_us,\n"
           "stand_off_corrections}.")
      .def("tracks", &PyScheduler::tracks, py::arg("time_s"),
           "The reported tracks at time_s: [{id, mean [x, vx, y, vy], covariance (4 x 4), existence}].")
      .def("handle", &PyScheduler::handle, py::arg("line"), py::arg("line_number") = 1,
           "One JSON line as `infosched serve` reads it; returns the reply line ('' where none).")
      .def_property_readonly("policy", &PyScheduler::policy);
}

}  // namespace infosched::python
