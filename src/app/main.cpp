// fsi: command-line front end of the toolkit. Thin: parses, dispatches, reports.
//
//   fsi run CASE.toml [-o OUTDIR] [--restart]
//   fsi describe [TYPE]
//   fsi verify [--tier unit|verification|validation|all]
//   fsi mesh plate|cylinder|hemisphere|annulus [options] -o FILE.msh
//   fsi --version

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/case_registry.hpp"
#include "app/describe.hpp"
#include "app/mesh_command.hpp"
#include "app/verify.hpp"
#include "core/error.hpp"
#include "core/heap_tuning.hpp"
#include "core/log.hpp"

namespace {

namespace fs = std::filesystem;
using namespace fsi;

enum ExitCode { kOk = 0, kFailure = 1, kInputError = 2, kNumericalError = 3 };

const app::CaseType& find_type(const fs::path& file) {
  // Read only [case].type first to pick the schema; the full validation follows.
  std::ifstream in(file);
  if (!in) throw InputError(fmt::format("{}: cannot open case file", file.string()));
  std::stringstream text;
  text << in.rdbuf();
  std::vector<std::string> names;
  for (const auto& t : app::case_types()) names.push_back(t.name);
  const std::string type = CaseFile::choice_before_schema(text.str(), file.string(), "case.type", names);
  for (const auto& t : app::case_types())
    if (t.name == type) return t;
  throw std::logic_error("case type '" + type + "' accepted but not registered");
}

int run_case(const fs::path& file, const fs::path& out_dir, const app::RunOptions& options) {
  if (!fs::exists(file)) throw InputError(fmt::format("{}: case file not found", file.string()));
  const app::CaseType& type = find_type(file);
  if (options.restart && !type.supports_restart) {
    std::string with;
    for (const auto& t : app::case_types())
      if (t.supports_restart) with += (with.empty() ? "" : ", ") + t.name;
    throw InputError(fmt::format(
        "{}: --restart: case type '{}' writes no checkpoints, so it cannot be restarted (restart is "
        "available for: {}); run it without --restart",
        file.string(), type.name, with.empty() ? "none" : with));
  }
  const CaseSchema schema = app::schema_for(type);
  const CaseFile c = CaseFile::load(file, schema);
  fs::path out = out_dir;
  if (out.empty()) out = fs::path("out") / c.string("case.name");
  log::info("fsi {}: {} case '{}' from {} -> {}", FSI_VERSION, type.name, c.string("case.name"),
            file.string(), out.string());
  io::OutputDir dir(out);
  dir.check_writable();  // before the solve, not after it
  dir.lock();            // the folder's only writer (a second run would clear this one's staging)
  type.run(c, dir, options);
  dir.commit();
  log::info("results written to {}", out.string());
  return kOk;
}

// Every key of each file against its case type's schema (names, types, ranges, choices)
// without running anything: for checking shipped and edited case files quickly. Checks
// that need the model (mesh groups, a grid's patches, one key against another) happen
// when the case runs.
int check_cases(const std::vector<std::string>& files) {
  for (const auto& name : files) {
    const fs::path file(name);
    if (!fs::exists(file)) throw InputError(fmt::format("{}: case file not found", file.string()));
    const app::CaseType& type = find_type(file);
    const CaseFile c = CaseFile::load(file, app::schema_for(type));
    log::info("{}: {} case '{}': every key known and within its range", file.string(), type.name,
              c.string("case.name"));
  }
  return kOk;
}

}  // namespace

int main(int argc, char** argv) {
  fsi::keep_freed_memory();  // solvers reallocate the same large blocks per iteration (heap_tuning.hpp)
  CLI::App cli{"fsi: verification-first fluid-structure interaction of flexible flapping and plunging wings"};
  cli.require_subcommand(0, 1);
  cli.set_version_flag("--version", std::string("fsi ") + FSI_VERSION);
  std::string level = "info";
  cli.add_option("--log-level", level, "debug, info, warn, error or off")->capture_default_str();

  auto* run = cli.add_subcommand("run", "run a case file");
  std::string case_file;
  std::string out_dir;
  app::RunOptions options;
  run->add_option("case", case_file, "case file (TOML)")->required();
  run->add_option("-o,--output", out_dir, "output folder (default: out/<case.name>)");
  run->add_flag("--restart", options.restart, "continue from the latest checkpoint in the output folder");

  auto* check = cli.add_subcommand("check", "check case files against their schema without running them");
  std::vector<std::string> check_files;
  check->add_option("cases", check_files, "case files (TOML)")->required();

  auto* describe =
      cli.add_subcommand("describe", "list every case-file key with default, unit and allowed values");
  std::string describe_type;
  describe->add_option("type", describe_type, "only this case type");

  auto* verify = cli.add_subcommand("verify", "run the verification tiers and print a summary table");
  std::string tier = "verification";
  verify->add_option("--tier", tier, "unit, verification, validation or all")
      ->check(CLI::IsMember({"unit", "verification", "validation", "all"}))
      ->capture_default_str();

  const app::MeshCommand mesh(cli);

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e);
  }

  try {
    log::set_level(log::parse_level(level));
    if (*run) return run_case(case_file, out_dir, options);
    if (*check) return check_cases(check_files);
    if (*describe) return app::describe(std::cout, describe_type);
    if (*verify) return app::verify(std::cout, tier, argv[0]);
    if (mesh.selected()) return mesh.run();
    std::cout << cli.help();
    return kOk;
  } catch (const InputError& e) {
    log::error("{}", e.what());
    return kInputError;
  } catch (const NumericalError& e) {
    log::error("{}", e.what());
    return kNumericalError;
  } catch (const Error& e) {
    log::error("{}", e.what());
    return kFailure;
  } catch (const std::exception& e) {
    log::error("internal error: {}", e.what());
    return kFailure;
  }
}
