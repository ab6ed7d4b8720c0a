// Every failure mode of the plugin loader gives a typed error naming the
// library (and never a crash), and created objects keep their library loaded.

#include <gtest/gtest.h>

#include <filesystem>
#include <initializer_list>
#include <string>

#include "infosched/errors.hpp"
#include "infosched/plugin/abi.hpp"
#include "infosched/plugin/plugin_registry.hpp"
#include "infosched/search/action_search.hpp"

namespace infosched {
namespace {

const std::filesystem::path kTestPlugins = INFOSCHED_TEST_PLUGIN_DIR;
const std::filesystem::path kBuiltins = INFOSCHED_BUILTIN_PLUGIN_DIR;

std::filesystem::path test_lib(const std::string& name) {
  return kTestPlugins / ("infosched_test_" + name + ".so");
}

template <typename E>
std::string load_error(const std::filesystem::path& file) {
  try {
    PluginLibrary::load(file);
  } catch (const E& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("wrong error type: ") + e.what();
  }
  return "no error";
}

void expect_contains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "message: " << text << "\nexpected: " << part;
}

// Loading `file` throws an E whose message holds every part.
template <typename E>
void expect_load_error(const std::filesystem::path& file, std::initializer_list<std::string> parts) {
  const std::string message = load_error<E>(file);
  for (const auto& part : parts) expect_contains(message, part);
}

TEST(PluginLoader, MissingFile) {
  expect_load_error<LibraryLoadError>(kTestPlugins / "nowhere.so", {"nowhere.so", "does not exist"});
}

TEST(PluginLoader, FileThatIsNotASharedLibrary) {
  expect_load_error<LibraryLoadError>(kTestPlugins / "not_a_library.so", {"not_a_library.so", "not a shared library"});
}

TEST(PluginLoader, LibraryWithoutManifest) {
  expect_load_error<ManifestError>(test_lib("no_manifest"), {"infosched_test_no_manifest.so",
                                                             "does not export the 'infosched_plugins' alias"});
}

TEST(PluginLoader, AbiMismatchNamesBothVersions) {
  expect_load_error<AbiMismatchError>(
      test_lib("wrong_abi"),
      {"infosched_test_wrong_abi.so", "ABI version 999", "this framework uses ABI version " + std::to_string(kPluginAbiVersion)});
}

TEST(PluginLoader, CompilerMismatch) {
  expect_load_error<AbiMismatchError>(test_lib("wrong_compiler"), {"msvc-19/msvcstl", INFOSCHED_COMPILER_TAG});
}

TEST(PluginRegistry, APluginReadingAnUndeclaredParameterIsReportedAsItsDefect) {
  PluginRegistry registry;
  registry.add_library(test_lib("reads_undeclared"));
  const PluginInfo p = registry.resolve(PluginKind::kSearch, "reads_undeclared");
  try {
    PluginRegistry::create_search(p, ParameterSet::resolve(p.descriptor->parameters, {}));
    FAIL() << "expected PluginFactoryError";
  } catch (const PluginFactoryError& e) {
    expect_contains(e.what(), "infosched_test_reads_undeclared.so");
    expect_contains(e.what(), "search plugin 'reads_undeclared' has a defect: it reads parameter 'sigma_ms', "
                              "which it does not declare (it declares: sigma_m); did you mean 'sigma_m'?");
    expect_contains(e.what(), "(the config is not at fault;");
  }
  // After validation every declared parameter is given or defaulted, so a
  // miss is always a name the plugin did not declare.
  const ParameterSet resolved = ParameterSet::resolve(p.descriptor->parameters, {});
  EXPECT_TRUE(resolved.has("sigma_m"));
  EXPECT_THROW(resolved.real("sigma_ms"), UndeclaredParameterError);
}

TEST(PluginLoader, RecordsWhetherALibraryWasOptimised) {
  EXPECT_FALSE(PluginLibrary::load(test_lib("unoptimised"))->optimised());
  // The other test plugins are built like this test, with the build type's flags.
#if defined(__OPTIMIZE__)
  EXPECT_TRUE(PluginLibrary::load(test_lib("test_plugins"))->optimised());
#else
  EXPECT_FALSE(PluginLibrary::load(test_lib("test_plugins"))->optimised());
#endif
}

TEST(PluginLoader, TwoPluginsWithOneNameInOneLibrary) {
  expect_load_error<ManifestError>(test_lib("duplicate_names"),
                                   {"infosched_test_duplicate_names.so", "two plugins share the name 'twin'"});
}

TEST(PluginLoader, ManifestFunctionThatThrows) {
  expect_load_error<ManifestError>(test_lib("manifest_throws"), {"plugin list exploded"});
}

TEST(PluginRegistry, NameClashAcrossLibrariesNamesBoth) {
  PluginRegistry registry;
  registry.add_directory(kBuiltins);
  try {
    registry.add_library(test_lib("clashing_name"));
    FAIL() << "expected ManifestError";
  } catch (const ManifestError& e) {
    expect_contains(e.what(), "infosched_test_clashing_name.so");
    expect_contains(e.what(), "infosched_search_fixed.so");
    expect_contains(e.what(), "search plugin 'fixed'");
  }
}

TEST(PluginRegistry, UnknownNameSuggestsAndListsKnownNames) {
  PluginRegistry registry;
  registry.add_directory(kBuiltins);
  try {
    registry.resolve(PluginKind::kSearch, "randm");
    FAIL() << "expected UnknownPluginError";
  } catch (const UnknownPluginError& e) {
    expect_contains(e.what(), "unknown search plugin 'randm' (did you mean 'random'?)");
    expect_contains(e.what(), "known search plugins: coordinate, fixed, grid, horizon, joint, nlopt, random, weighted_best");
  }
}

TEST(PluginRegistry, ReferenceToAPluginInAParticularLibrary) {
  PluginRegistry registry;
  const auto p = registry.resolve(PluginKind::kSearch, test_lib("test_plugins").string() + ":schema_demo");
  EXPECT_EQ(p.descriptor->name, "schema_demo");
  EXPECT_THROW(registry.resolve(PluginKind::kSearch, test_lib("test_plugins").string() + ":schema_dem"),
               UnknownPluginError);
  EXPECT_THROW(registry.resolve(PluginKind::kSearch, (kTestPlugins / "gone.so:x").string()),
               LibraryLoadError);
}

TEST(PluginRegistry, FactoryThatThrowsCarriesTheMessage) {
  PluginRegistry registry;
  const auto p = registry.resolve(PluginKind::kSearch, test_lib("test_plugins").string() + ":throws_on_create");
  try {
    PluginRegistry::create_search(p, ParameterSet{});
    FAIL() << "expected PluginFactoryError";
  } catch (const PluginFactoryError& e) {
    expect_contains(e.what(), "infosched_test_test_plugins.so");
    expect_contains(e.what(), "search plugin 'throws_on_create' refused to start: gain and mode do not go together");
  }
}

TEST(PluginRegistry, BrokenLibrariesOnTheSearchPathAreReportedNotFatal) {
  PluginRegistry registry;
  registry.add_directory(kTestPlugins);
  // The well-formed libraries loaded; each broken one left a message.
  EXPECT_NO_THROW(registry.resolve(PluginKind::kSearch, "schema_demo"));
  EXPECT_GE(registry.load_problems().size(), 5u);
  try {
    registry.resolve(PluginKind::kSearch, "nothing_like_it");
    FAIL() << "expected UnknownPluginError";
  } catch (const UnknownPluginError& e) {
    expect_contains(e.what(), "failed to load");
  }
}

TEST(PluginRegistry, ObjectsKeepTheirLibraryLoaded) {
  std::shared_ptr<ActionSearch> search;
  std::weak_ptr<const PluginLibrary> library;
  {
    PluginRegistry registry;
    registry.add_directory(kBuiltins);
    const auto p = registry.resolve(PluginKind::kSearch, "fixed");
    library = p.library;
    search = PluginRegistry::create_search(p, ParameterSet::resolve(p.descriptor->parameters, {}));
  }
  // The registry is gone; the object still holds the library.
  ASSERT_FALSE(library.expired());
  EXPECT_FALSE(search->capabilities().optimises);
  search.reset();  // runs the plugin's destructor: its code must still be loaded
  EXPECT_TRUE(library.expired());
}

TEST(PluginRegistry, LoadingTheSameFileTwiceIsANoOp) {
  PluginRegistry registry;
  const auto a = registry.add_library(kBuiltins / "infosched_search_fixed.so");
  const auto b = registry.add_library(kBuiltins / "infosched_search_fixed.so");
  EXPECT_EQ(a.get(), b.get());
  EXPECT_EQ(registry.plugins().size(), 1u);
}

TEST(PluginRegistry, WrongKindIsReported) {
  PluginRegistry registry;
  registry.add_directory(kBuiltins);
  EXPECT_THROW(registry.resolve(PluginKind::kSensor, "fixed"), UnknownPluginError);
}

}  // namespace
}  // namespace infosched
