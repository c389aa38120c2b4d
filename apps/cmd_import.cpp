// `arfds import daveml FILE.dml [--out DIR]`: a DAVE-ML model as an editable diagram
// (YAML) and CSV tables (daveml/export_yaml.hpp; docs/vehicles.md).
#include <cstring>
#include <iostream>
#include <string>

#include "apps/commands.hpp"
#include "daveml/export_yaml.hpp"
#include "engine/kernel/error.hpp"

namespace {

const char* kImportHelp =
    "usage: arfds import daveml FILE.dml [--out DIR]\n"
    "\n"
    "Write the DAVE-ML model FILE.dml as an arfds diagram DIR/<stem>.yaml and one\n"
    "long-format CSV per gridded table (DIR/<stem>_<varID>.csv), for editing. Blocks are\n"
    "named by the file's varIDs; the file's inputs are the diagram's inputs. DIR defaults\n"
    "to the current folder. To use the file as it is, use a `daveml` block instead.\n";

int cmd_import(int argc, char** argv) {
  if (argc >= 2 && (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))) {
    std::cout << kImportHelp;
    return 0;
  }
  if (argc < 3 || std::strcmp(argv[1], "daveml") != 0) {
    std::cerr << kImportHelp;
    return 2;
  }
  std::string in = argv[2], out = ".";
  for (int i = 3; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--out") && i + 1 < argc) {
      out = argv[++i];
    } else {
      std::cerr << "arfds: import: unknown argument '" << argv[i] << "'\n" << kImportHelp;
      return 2;
    }
  }
  try {
    const auto m = arfds::daveml::Model::load(in);
    const auto path = arfds::daveml::write_yaml(m, out);
    std::cout << "wrote " << path.string() << " (" << m.variables().size() << " variables, " << m.tables().size()
              << " tables)\n";
    return 0;
  } catch (const arfds::LoadError& e) {
    std::cerr << e.what() << "\n";
    return 3;
  }
}

const arfds::app::CommandRegistrar reg{"import", "write a DAVE-ML model as YAML + CSV (arfds import --help)", &cmd_import};

}  // namespace
