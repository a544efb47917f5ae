// The loader against real shared libraries: the shipped plugins, a good test library and one
// deliberately broken library per way a plugin can be malformed.
#include "plugin/catalog.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "vertisim/sdk/charger_model.hpp"
#include "vertisim/sdk/wind_model.hpp"

namespace vertisim::plugin {
namespace {

namespace fs = std::filesystem;

fs::path case_folder(const std::string& name) {
  return fs::path(VERTISIM_TEST_PLUGIN_ROOT) / name;
}

fs::path case_library(const std::string& name) {
  return case_folder(name) / ("libvertisim_test_" + name + ".so");
}

std::string refusal_of(const std::string& name) {
  PluginCatalog catalog;
  EXPECT_FALSE(catalog.load_library(case_library(name)));
  EXPECT_TRUE(catalog.plugins().empty());
  return catalog.refusals().empty() ? std::string() : catalog.refusals().front().reason;
}

struct Harness {
  sdk::ParamNode node = sdk::ParamNode::make_map();
  sdk::ScenarioInfo scenario{};
  std::optional<sdk::Params> params;
  sdk::PluginContext context() {
    params.emplace(node, "plugins.wind.params");
    return sdk::PluginContext{*params, sdk::Log{}, scenario, "plugins.wind", 7};
  }
};

TEST(Catalog, LoadsEveryShippedPlugin) {
  PluginCatalog catalog;
  catalog.scan({{VERTISIM_SHIPPED_PLUGIN_DIR, "build tree"}});
  EXPECT_TRUE(catalog.refusals().empty())
      << catalog.refusals().front().library << ": " << catalog.refusals().front().reason;
  ASSERT_FALSE(catalog.plugins().empty());
  // At least one plugin of each kind ships.
  for (auto kind : {sdk::PluginKind::wind, sdk::PluginKind::aircraft, sdk::PluginKind::charger,
                    sdk::PluginKind::demand, sdk::PluginKind::dispatch, sdk::PluginKind::output}) {
    const bool found = std::any_of(catalog.plugins().begin(), catalog.plugins().end(),
                                   [&](const PluginInfo& p) { return p.kind == kind; });
    EXPECT_TRUE(found) << "no shipped " << sdk::to_string(kind) << " plugin";
  }
  for (const auto& p : catalog.plugins()) {
    EXPECT_TRUE(p.name.starts_with(std::string(sdk::to_string(p.kind)) + ".")) << p.name;
    EXPECT_FALSE(p.version.empty()) << p.name;
  }
}

TEST(Catalog, GoodLibraryOffersItsPluginsAndCreatesConfiguredInstances) {
  PluginCatalog catalog;
  ASSERT_TRUE(catalog.load_library(case_library("good")));
  ASSERT_EQ(catalog.plugins().size(), 2u);
  EXPECT_EQ(catalog.plugins()[0].name, "wind.test");
  EXPECT_EQ(catalog.plugins()[0].kind, sdk::PluginKind::wind);
  EXPECT_EQ(catalog.plugins()[0].version, "0.1.0");
  EXPECT_EQ(catalog.plugins()[1].name, "charger.test");

  Harness h;
  h.node.set("speed", sdk::ParamNode::make_scalar("20 mph"));
  auto wind = catalog.create<sdk::WindModel>("wind.test", h.context());
  ASSERT_TRUE(wind);
  EXPECT_NEAR(wind->wind({}).east, 20 * 0.44704, 1e-12);
}

TEST(Catalog, InstanceOutlivesTheCatalogThatMadeIt) {
  PluginInstance<sdk::ChargerModel> charger;
  Harness h;
  {
    PluginCatalog catalog;
    ASSERT_TRUE(catalog.load_library(case_library("good")));
    charger = catalog.create<sdk::ChargerModel>("charger.test", h.context());
  }
  // The library stays loaded through the instance: calling into it still works.
  EXPECT_DOUBLE_EQ(charger->battery_power_w(0.5, 1.0), 1000.0);
  charger.reset();
  EXPECT_FALSE(charger);
}

TEST(Catalog, RefusesWrongAbiVersionBeforeAnythingElse) {
  const std::string reason = refusal_of("wrong_abi");
  EXPECT_NE(reason.find("built against SDK ABI version " + std::to_string(sdk::kAbiVersion + 998)),
            std::string::npos)
      << reason;
  EXPECT_NE(reason.find("rebuild the plugin"), std::string::npos) << reason;
}

TEST(Catalog, RefusesWrongManifestSize) {
  const std::string reason = refusal_of("wrong_manifest_size");
  EXPECT_NE(
      reason.find("manifest is " + std::to_string(sizeof(sdk::PluginManifest) + 8) + " bytes"),
      std::string::npos)
      << reason;
}

TEST(Catalog, RefusesWrongEntrySize) {
  const std::string reason = refusal_of("wrong_entry_size");
  EXPECT_NE(
      reason.find("plugin entries are " + std::to_string(sizeof(sdk::PluginEntry) - 8) + " bytes"),
      std::string::npos)
      << reason;
}

TEST(Catalog, RefusesLibraryWithoutManifestSymbol) {
  const std::string reason = refusal_of("missing_symbol");
  EXPECT_NE(reason.find("no 'vertisim_plugin_manifest' symbol"), std::string::npos) << reason;
}

TEST(Catalog, RefusesDuplicatePluginNameAcrossLibraries) {
  PluginCatalog catalog;
  ASSERT_TRUE(catalog.load_library(case_library("good")));
  EXPECT_FALSE(catalog.load_library(case_library("duplicate_name")));
  ASSERT_EQ(catalog.refusals().size(), 1u);
  const std::string& reason = catalog.refusals()[0].reason;
  EXPECT_NE(reason.find("duplicate plugin name 'wind.test': already provided by " +
                        case_library("good").string()),
            std::string::npos)
      << reason;
  // The first provider is kept.
  EXPECT_EQ(catalog.find("wind.test")->version, "0.1.0");
}

TEST(Catalog, RefusesDuplicatePluginNameWithinALibrary) {
  const std::string reason = refusal_of("duplicate_within");
  EXPECT_NE(reason.find("duplicate plugin name 'wind.twice' within the library"), std::string::npos)
      << reason;
}

TEST(Catalog, RefusesNameThatDoesNotMatchTheKind) {
  const std::string reason = refusal_of("wrong_prefix");
  EXPECT_NE(reason.find(
                "plugin 'charger.misnamed' is a wind plugin, so its name must start with 'wind.'"),
            std::string::npos)
      << reason;
}

TEST(Catalog, RefusesAFileThatIsNotALibrary) {
  const fs::path folder = fs::temp_directory_path() / "vertisim-catalog-test";
  fs::create_directories(folder);
  const fs::path fake = folder / "libnot_a_library.so";
  std::ofstream(fake) << "this is text, not ELF\n";
  PluginCatalog catalog;
  catalog.scan({{folder, "test"}});
  ASSERT_EQ(catalog.refusals().size(), 1u);
  EXPECT_EQ(catalog.refusals()[0].library, fake);
  EXPECT_NE(catalog.refusals()[0].reason.find("not a loadable library"), std::string::npos)
      << catalog.refusals()[0].reason;
  fs::remove_all(folder);
}

TEST(Catalog, ScanShadowsALibraryFileNameSeenInAnEarlierFolder) {
  PluginCatalog catalog;
  catalog.scan({{case_folder("good"), "first"}, {case_folder("good"), "again"}});
  EXPECT_EQ(catalog.plugins().size(), 2u);
  EXPECT_TRUE(catalog.refusals().empty());
  EXPECT_EQ(catalog.shadowed().size(), 1u);
}

TEST(Catalog, UnknownPluginSuggestsTheClosestOfItsKind) {
  PluginCatalog catalog;
  ASSERT_TRUE(catalog.load_library(case_library("good")));
  Harness h;
  try {
    catalog.create<sdk::WindModel>("wind.tset", h.context(), sdk::SourceMark{"s.yaml", 12, 13});
    FAIL() << "expected an error";
  } catch (const sdk::ParamError& e) {
    EXPECT_STREQ(e.what(),
                 "s.yaml:12:13: plugins.wind.plugin: unknown plugin 'wind.tset'; did you mean "
                 "'wind.test'? available wind plugins: wind.test");
  }
}

TEST(Catalog, UnknownPluginNamesTheFoldersSearched) {
  PluginCatalog catalog;
  const fs::path missing = case_folder("no-such-folder");
  catalog.scan({{case_folder("good"), "--plugin-path"}, {missing, "install prefix"}});
  Harness h;
  try {
    catalog.create<sdk::WindModel>("wind.tset", h.context(), sdk::SourceMark{"s.yaml", 12, 13});
    FAIL() << "expected an error";
  } catch (const sdk::ParamError& e) {
    EXPECT_EQ(std::string(e.what()),
              "s.yaml:12:13: plugins.wind.plugin: unknown plugin 'wind.tset'; did you mean "
              "'wind.test'? available wind plugins: wind.test; folders searched: " +
                  case_folder("good").string() + " (--plugin-path), " + missing.string() +
                  " (install prefix, missing)");
  }
}

TEST(Catalog, PluginOfTheWrongKindIsRejected) {
  PluginCatalog catalog;
  ASSERT_TRUE(catalog.load_library(case_library("good")));
  Harness h;
  EXPECT_THROW(
      {
        try {
          catalog.create<sdk::WindModel>("charger.test", h.context());
        } catch (const sdk::ParamError& e) {
          EXPECT_NE(std::string(e.what()).find(
                        "'charger.test' is a charger plugin, expected a wind plugin"),
                    std::string::npos);
          throw;
        }
      },
      sdk::ParamError);
}

TEST(Catalog, ParameterThePluginDoesNotKnowIsRejectedWithSuggestion) {
  PluginCatalog catalog;
  ASSERT_TRUE(catalog.load_library(case_library("good")));
  Harness h;
  h.node.set("sped", sdk::ParamNode::make_scalar("3 m/s", {"s.yaml", 4, 14}));
  h.node.entries.back().key_mark = {"s.yaml", 4, 7};
  try {
    catalog.create<sdk::WindModel>("wind.test", h.context());
    FAIL() << "expected an error";
  } catch (const sdk::ParamError& e) {
    const std::string what = e.what();
    EXPECT_NE(
        what.find(
            "s.yaml:4:7: plugins.wind.params.sped: unknown key 'sped'; did you mean 'speed'?"),
        std::string::npos)
        << what;
  }
}

TEST(Catalog, BadParameterValueKeepsItsLocation) {
  PluginCatalog catalog;
  ASSERT_TRUE(catalog.load_library(case_library("good")));
  Harness h;
  h.node.set("speed", sdk::ParamNode::make_scalar("fast", {"s.yaml", 5, 14}));
  try {
    catalog.create<sdk::WindModel>("wind.test", h.context());
    FAIL() << "expected an error";
  } catch (const sdk::ParamError& e) {
    EXPECT_EQ(e.mark().line, 5);
    EXPECT_EQ(e.key_path(), "plugins.wind.params.speed");
    EXPECT_NE(std::string(e.what()).find("found 'fast'"), std::string::npos) << e.what();
  }
}

TEST(Catalog, PluginThatThrowsInConfigureBecomesAPluginError) {
  PluginCatalog catalog;
  ASSERT_TRUE(catalog.load_library(case_library("good")));
  Harness h;
  h.node.set("throw_in_configure", sdk::ParamNode::make_scalar("true"));
  try {
    catalog.create<sdk::WindModel>("wind.test", h.context());
    FAIL() << "expected an error";
  } catch (const PluginError& e) {
    EXPECT_STREQ(
        e.what(),
        "plugin 'wind.test' (plugins.wind) failed in configure: configure was told to fail");
  }
}

TEST(Catalog, PluginThatThrowsInACallBecomesAPluginErrorThatOutlivesTheLibrary) {
  std::string message;
  {
    PluginCatalog catalog;
    ASSERT_TRUE(catalog.load_library(case_library("good")));
    Harness h;
    h.node.set("throw_in_call", sdk::ParamNode::make_scalar("yes"));
    auto wind = catalog.create<sdk::WindModel>("wind.test", h.context());
    try {
      wind.call("wind", [](const sdk::WindModel& w) { return w.wind({}); });
      FAIL() << "expected an error";
    } catch (const PluginError& e) {
      wind.reset();  // the library may go now: the error is the host's own copy
      message = e.what();
    }
  }
  EXPECT_EQ(message, "plugin 'wind.test' (plugins.wind) failed in wind: wind was told to fail");
}

TEST(Catalog, ReadsDeclaredParametersFromTheManifestWithoutCreatingAPlugin) {
  PluginCatalog catalog;
  ASSERT_TRUE(catalog.load_library(case_library("declared")));
  const PluginInfo* info = catalog.find("wind.declared");
  ASSERT_NE(info, nullptr);
  EXPECT_TRUE(info->declares_parameters);
  ASSERT_EQ(info->parameters.size(), 3u);
  EXPECT_EQ(info->parameters[0].name, "speed");
  EXPECT_EQ(info->parameters[0].kind, sdk::ParamKind::quantity);
  EXPECT_EQ(info->parameters[0].unit, "m/s");
  EXPECT_EQ(info->parameters[0].fallback, "10 m/s");
  EXPECT_EQ(info->parameters[0].range, ">= 0");
  EXPECT_EQ(info->parameters[0].doc, "wind speed");
  EXPECT_EQ(info->parameters[2].name, "gust_speed");
  // A library that does not declare: known as such, and its getters stay unchecked.
  ASSERT_TRUE(catalog.load_library(case_library("good")));
  EXPECT_FALSE(catalog.find("wind.test")->declares_parameters);
}

TEST(Catalog, EveryShippedPluginDeclaresItsParameters) {
  PluginCatalog catalog;
  catalog.scan({{VERTISIM_SHIPPED_PLUGIN_DIR, "build tree"}});
  ASSERT_FALSE(catalog.plugins().empty());
  for (const auto& p : catalog.plugins()) {
    EXPECT_TRUE(p.declares_parameters) << p.name;
    for (const auto& spec : p.parameters)
      EXPECT_FALSE(spec.doc.empty()) << p.name << " " << spec.name;
  }
}

TEST(Catalog, DeclaredKeyNotReadIsAcceptedAndAMisspeltOneSuggestsFromTheDeclaration) {
  PluginCatalog catalog;
  ASSERT_TRUE(catalog.load_library(case_library("declared")));
  {
    Harness h;
    h.node.set("gust_speed", sdk::ParamNode::make_scalar("3 m/s"));
    auto wind = catalog.create<sdk::WindModel>("wind.declared", h.context());
    EXPECT_NEAR(wind->wind({}).east, 10.0, 1e-12);
  }
  Harness h;
  h.node.set("gust_sped", sdk::ParamNode::make_scalar("3 m/s", {"s.yaml", 4, 19}));
  h.node.entries.back().key_mark = {"s.yaml", 4, 7};
  try {
    catalog.create<sdk::WindModel>("wind.declared", h.context());
    FAIL() << "expected an error";
  } catch (const sdk::ParamError& e) {
    EXPECT_STREQ(e.what(),
                 "s.yaml:4:7: plugins.wind.params.gust_sped: unknown key 'gust_sped'; did you "
                 "mean 'gust_speed'? (known keys: speed, gusty, gust_speed)");
  }
}

TEST(Catalog, PluginReadingAnUndeclaredKeyFailsNamingThePluginAndTheKey) {
  PluginCatalog catalog;
  ASSERT_TRUE(catalog.load_library(case_library("declared")));
  Harness h;
  try {
    catalog.create<sdk::WindModel>("wind.drifting", h.context());
    FAIL() << "expected an error";
  } catch (const PluginError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("plugin 'wind.drifting'"), std::string::npos) << what;
    EXPECT_NE(what.find("reads parameter 'direction' (plugins.wind.params.direction) that its "
                        "parameters() does not declare"),
              std::string::npos)
        << what;
  }
}

TEST(Catalog, RefusesAMalformedDeclaration) {
  const std::string reason = refusal_of("bad_declaration");
  EXPECT_NE(reason.find("plugin 'wind.twice_declared' declares parameter 'speed' twice"),
            std::string::npos)
      << reason;
}

// A library whose static constructor crashes: probed in a child process it is refused with the
// signal, and the host goes on (without probing, loading it would end this test process).
TEST(Catalog, ProbingInAChildRefusesALibraryThatCrashesWhileLoading) {
  PluginCatalog catalog;
  catalog.set_probe_in_child(true);
  catalog.scan({{case_folder("crash_on_load"), "test"}, {case_folder("good"), "test"}});
  ASSERT_EQ(catalog.refusals().size(), 1u);
  EXPECT_NE(catalog.refusals()[0].reason.find("crashed while loading, killed by signal 11"),
            std::string::npos)
      << catalog.refusals()[0].reason;
  EXPECT_EQ(
      catalog.refusals()[0].library.filename().string().find("crash_on_load") != std::string::npos,
      true);
  EXPECT_NE(catalog.find("wind.test"), nullptr) << "the other folders are still scanned";
}

// A crash inside a guarded call names the plugin, its instance and the call on stderr before
// the signal ends the process, and exit() called by a plugin becomes exit status 70.
// Recursion the compiler can neither end nor turn into a loop: each frame keeps a buffer it
// reads after the call.
volatile bool g_keep_recursing = true;
[[gnu::noinline]] int recurse_forever(int depth) {
  volatile char frame[256];
  frame[depth % 256] = static_cast<char>(depth);
  if (!g_keep_recursing) return frame[0];
  return recurse_forever(depth + 1) + frame[(depth * 7) % 256];
}

TEST(CatalogDeathTest, ACrashInAPluginCallNamesThePluginAndTheCall) {
  EXPECT_EXIT(
      {
        install_fatal_reports();
        guarded_call("wind.test", "plugins.wind", "wind", [] { std::raise(SIGSEGV); });
      },
      ::testing::KilledBySignal(SIGSEGV),
      "vertisim: fatal: signal 11 \\(segmentation fault\\) in plugin wind.test \\(plugins.wind\\) "
      "during wind");
  EXPECT_EXIT(
      {
        install_fatal_reports();
        guarded_call("dispatch.test", "plugins.dispatch", "on_event", [] { std::abort(); });
      },
      ::testing::KilledBySignal(SIGABRT),
      "signal 6 \\(aborted\\) in plugin dispatch.test \\(plugins.dispatch\\) during on_event");
  // A stack overflow: the report runs on its own signal stack.
  EXPECT_EXIT(
      {
        install_fatal_reports();
        guarded_call("aircraft.test", "plugins.aircraft", "power_w",
                     [] { std::printf("%d\n", recurse_forever(1)); });
      },
      ::testing::KilledBySignal(SIGSEGV),
      "signal 11 \\(segmentation fault\\) in plugin aircraft.test \\(plugins.aircraft\\) during "
      "power_w");
  EXPECT_EXIT(
      {
        install_fatal_reports();
        guarded_call("wind.test", "plugins.wind", "wind", [] { std::exit(0); });
      },
      ::testing::ExitedWithCode(kPluginExitStatus),
      "vertisim: fatal: plugin wind.test \\(plugins.wind\\) during wind called exit\\(\\)");
  // Outside plugin code, exit() is an ordinary exit.
  EXPECT_EXIT(
      {
        install_fatal_reports();
        std::exit(3);
      },
      ::testing::ExitedWithCode(3), "");
}

}  // namespace
}  // namespace vertisim::plugin
