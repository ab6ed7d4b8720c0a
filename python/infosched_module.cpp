// The Python module `infosched` (pybind11): the program's commands as
// functions, for notebooks and scripts. Each calls the same code as the CLI
// (the infosched_commands library), so a config error reads the same and a
// run's summary is the CLI's to the last digit.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "bindings.hpp"
#include "infosched/app/experiment_runner.hpp"
#include "infosched/app/loaded_experiment.hpp"
#include "infosched/app/plugin_catalogue.hpp"
#include "infosched/app/reward_case_evaluation.hpp"
#include "infosched/config/reward_case.hpp"
#include "infosched/errors.hpp"
#include "infosched/math/random.hpp"
#include "infosched/metrics/metric_option_keys.hpp"
#include "infosched/tracking/tracker_option_keys.hpp"
#include "infosched/version.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace infosched::python {

namespace {

py::object json_loads(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A CSV the run wrote, as a numpy structured array (one field per column).
py::object read_table(const fs::path& file) {
  return py::module_::import("numpy").attr("genfromtxt")(file.string(), py::arg("delimiter") = ",",
                                                         py::arg("names") = true, py::arg("dtype") = py::none(),
                                                         py::arg("encoding") = "utf-8");
}

py::dict validate(const std::string& path) {
  PluginRegistry registry = app::default_registry();
  const ExperimentConfig config = load_experiment_config(path, registry);
  instantiate_plugins(config);
  py::list policies;
  for (const auto& p : config.policies) policies.append(p.name);
  py::dict out;
  out["config"] = path;
  out["platforms"] = config.scenario.platforms.size();
  out["policies"] = policies;
  out["realisations"] = config.experiment.realisations;
  out["seed"] = config.experiment.seed;
  return out;
}

py::object value_object(const ParameterValue& v) {
  return std::visit([](const auto& x) -> py::object { return py::cast(x); }, v);
}

// The config as read and validated: what a run would use, defaults filled in.
py::dict load_config(const std::string& path) {
  PluginRegistry registry = app::default_registry();
  const ExperimentConfig config = load_experiment_config(path, registry);
  instantiate_plugins(config);
  const auto plugin = [](const PluginReference& r) {
    py::dict params;
    for (const auto& [name, value] : r.parameters.values()) params[py::str(name)] = value_object(value);
    return py::dict(py::arg("plugin") = r.plugin.descriptor->name, py::arg("params") = params);
  };
  py::dict experiment(py::arg("name") = config.experiment.name, py::arg("realisations") = config.experiment.realisations,
                      py::arg("seed") = config.experiment.seed, py::arg("threads") = config.experiment.threads,
                      py::arg("output_dir") = config.experiment.output_dir.string());
  py::list platforms;
  for (std::size_t i = 0; i < config.scenario.platforms.size(); ++i) {
    const PlatformSpec& p = config.scenario.platforms[i];
    py::list sensors;
    for (std::size_t k = 0; k < p.sensors.size(); ++k) {
      const SensorInstance& s = p.sensors[k];
      py::dict sensor = plugin(config.sensor_plugins[i][k]);
      sensor["name"] = s.name;
      sensor["false_alarm_rate_hz"] = s.false_alarm_rate_hz;
      sensors.append(sensor);
    }
    platforms.append(py::dict(py::arg("name") = p.name, py::arg("sensors") = sensors));
  }
  py::list policies;
  for (const auto& p : config.policies) {
    py::dict policy(py::arg("name") = p.name, py::arg("search") = plugin(p.search),
                    py::arg("lookahead_s") = p.lookahead_s, py::arg("stand_off_m") = p.stand_off_m);
    policy["reward"] = p.reward ? py::object(plugin(*p.reward)) : py::object(py::none());
    policies.append(policy);
  }
  // Every declared tracker and metrics option, by its config path.
  py::dict tracker, metrics;
  for (const auto& key : tracker_option_keys()) tracker[py::str(key.path())] = value_object(key.get(config.tracker));
  for (const auto& key : metric_option_keys()) metrics[py::str(key.path())] = value_object(key.get(config.metrics));
  py::dict out(py::arg("config") = path, py::arg("description") = config.description, py::arg("experiment") = experiment,
               py::arg("platforms") = platforms, py::arg("policies") = policies, py::arg("tracker") = tracker,
               py::arg("metrics") = metrics);
  return out;
}

py::dict run(const std::string& config, int runs, int threads, long long seed, const std::string& out,
             const std::vector<std::string>& policies, bool resume, const py::dict& set) {
  app::RunOptions o;
  o.config = config;
  // {path: value}: a str is YAML text as on the command line; anything else
  // is written as JSON, which YAML reads (False -> false, [1, 2], {"a": 1}).
  const py::object dumps = py::module_::import("json").attr("dumps");
  for (const auto& [path, value] : set) {
    const std::string text = py::isinstance<py::str>(value) ? value.cast<std::string>() : dumps(value).cast<std::string>();
    o.sets.push_back(py::str(path).cast<std::string>() + "=" + text);
  }
  o.runs = runs;
  o.threads = threads;
  o.seed = seed;
  o.policies = policies;
  o.resume = resume;
  o.out = out;  // empty: the config's output_dir, as the CLI
  // Ctrl-C: Python's handler only sets a flag; the thread that called run()
  // (which runs realisations too) takes the GIL between realisations to
  // ask whether a signal arrived, and every thread then stops starting new
  // ones. The records written so far stay, for resume=True.
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<bool> interrupted{false};
  o.stop_requested = [&] {
    if (!interrupted && std::this_thread::get_id() == caller) {
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) interrupted = true;
    }
    return interrupted.load();
  };
  fs::path dir;
  try {
    py::gil_scoped_release released;
    dir = app::run_experiment(o).out;
  } catch (const app::RunInterrupted&) {
    throw py::error_already_set();  // the KeyboardInterrupt PyErr_CheckSignals raised
  }
  py::dict result;
  result["out"] = dir.string();
  result["summary"] = json_loads(read_text(dir / "summary.json"));
  result["timeseries"] = read_table(dir / "timeseries.csv");
  result["runs"] = read_table(dir / "runs.csv");
  return result;
}

py::object plugins() { return json_loads(app::plugins_json().dump()); }

py::list describe(const std::string& name) {
  py::list matches;
  for (const auto& p : plugins()) {
    if (p["name"].cast<std::string>() == name) matches.append(p);
  }
  if (matches.empty()) {
    throw py::key_error("no plugin named '" + name + "' (infosched.plugins() lists them)");
  }
  return matches;
}

py::object reward_case(const std::string& path) {
  PluginRegistry registry = app::default_registry();
  return json_loads(app::evaluate_reward_case(load_reward_case(path, registry)).dump());
}

}  // namespace

}  // namespace infosched::python

PYBIND11_MODULE(infosched, m) {
  using namespace infosched;
  using namespace infosched::python;
  m.doc() = "infosched: information-driven scheduling and control of passive sensors";
  m.attr("__version__") = library_version();

  // Errors: ConfigError carries where the problem is (file, line, column,
  // key_path) and what (problem); the others are infosched.Error.
  static py::exception<Error> error(m, "Error");
  static py::exception<ConfigError> config_error(m, "ConfigError", error.ptr());
  static py::exception<PluginError> plugin_error(m, "PluginError", error.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ConfigError& e) {
      PyObject* type = config_error.ptr();
      py::object value = py::reinterpret_borrow<py::object>(type)(e.what());
      value.attr("file") = e.where().file;
      value.attr("line") = e.where().line;
      value.attr("column") = e.where().column;
      value.attr("key_path") = e.where().key_path;
      value.attr("problem") = e.problem();
      PyErr_SetObject(type, value.ptr());
    } catch (const PluginError& e) {
      plugin_error(e.what());
    } catch (const Error& e) {
      error(e.what());
    }
  });

  m.def("validate", &validate, py::arg("path"),
        "Check an experiment config without running it, as `infosched validate`.\n\n"
        "Returns {config, platforms, policies, realisations, seed}; raises infosched.ConfigError\n"
        "(with .file, .line, .column, .key_path, .problem) on a bad config.");
  m.def("load_config", &load_config, py::arg("path"),
        "Read and validate an experiment config as a run would: {config, description, experiment,\n"
        "platforms, policies (plugins with their parameters, defaults filled in), tracker and\n"
        "metrics (every option by its config path)}. Raises infosched.ConfigError like validate().");
  m.def("run", &run, py::arg("config"), py::arg("runs") = 0, py::arg("threads") = 0, py::arg("seed") = -1,
        py::arg("out") = "", py::arg("policies") = std::vector<std::string>{}, py::arg("resume") = false,
        py::arg("set") = py::dict(),
        "Run every policy of a config over Monte Carlo realisations, as `infosched run --no-plot`.\n\n"
        "runs, threads, seed: 0 / 0 / -1 take the config's. out: the output directory (default:\n"
        "the config's output_dir), which holds the same files as the CLI's. set: config values\n"
        "changed for this run, {path: value} as `--set path=value` (a str is YAML text, anything\n"
        "else is written as JSON); out is required with it and gets the changed config.yaml. Returns\n"
        "{out, summary (summary.json as a dict), timeseries and runs (numpy structured arrays of\n"
        "timeseries.csv and runs.csv)}. The GIL is released while it runs; Ctrl-C stops it after the\n"
        "realisations under way (KeyboardInterrupt), and resume=True carries on from their records.");
  m.def("plugins", &plugins, "Every loadable plugin with its parameters, as `infosched plugins list --json`.");
  m.def("describe", &describe, py::arg("name"),
        "The plugins named `name` (one per kind), with their parameters, as `infosched plugins describe`.");
  m.def("reward_case", &reward_case, py::arg("path"),
        "Evaluate a reward case file, as `infosched reward CASE.json`: {rewards, std_errors}, and\n"
        "with top_k in the case the best joint actions (top).");
  bind_evaluation(m);
  bind_scheduler(m);
}
