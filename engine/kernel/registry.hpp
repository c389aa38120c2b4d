// The block type registry: YAML `type:` name -> factory, with the declaration of the type's
// parameters and ports that BlockSetup, `arfds blocks`, `arfds params` and `arfds schema`
// read (docs/architecture.md, "How to write a block").
//
// Register a block type in its .cpp file, declaring every parameter once:
//
//   ARFDS_REGISTER_BLOCK(Gain, "gain", "y = k*u",
//       (std::vector<ParamDoc>{pd::run("k", "-", "gain")}),   // engine/kernel/param_doc.hpp
//       (std::vector<std::string>{"u"}), (std::vector<std::string>{"y"}))  // ports
//
// and read it in the constructor by name alone: `k_(s.param("k"))`.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/kernel/param_doc.hpp"

namespace arfds {

class Block;
class BlockSetup;

struct BlockTypeInfo {
  std::string type;
  std::string summary;
  std::vector<ParamDoc> params;
  // Ports as documented: the name, then optionally a note ("udot (optional)",
  // "rate (units/s)"); a variadic block documents "u1..un (list)".
  std::vector<std::string> inputs;
  std::vector<std::string> outputs;
  std::function<std::unique_ptr<Block>(BlockSetup&)> make;

  const ParamDoc* param(const std::string& name) const;
};

class BlockRegistry {
 public:
  static BlockRegistry& instance();
  // Runs from static initialisers, so it never throws: a second registration of a type name
  // is kept aside and reported by find() and all() (the first use, `arfds blocks`).
  void add(BlockTypeInfo info) noexcept;
  // Both throw std::logic_error naming every type registered twice.
  const BlockTypeInfo* find(const std::string& type) const;
  const std::map<std::string, BlockTypeInfo>& all() const;

 private:
  void check() const;
  std::map<std::string, BlockTypeInfo> types_;
  std::vector<std::string> duplicates_;
  bool out_of_memory_ = false;
};

struct BlockRegistrar {
  explicit BlockRegistrar(BlockTypeInfo info) noexcept { BlockRegistry::instance().add(std::move(info)); }
};

// Registration runs from static initialisers; the block libraries are linked
// whole-archive (CMakeLists.txt, target arfds_all) so none is dropped.
// With a factory `std::unique_ptr<Block>(BlockSetup&)` that may pick one of several
// implementations from the configuration (sum, product and logic pick an unrolled one for a
// few inputs, blocks/by_arity.hpp). ID only names the registrar object.
#define ARFDS_REGISTER_BLOCK_FACTORY(ID, TYPE, SUMMARY, PARAMS, INPUTS, OUTPUTS, FACTORY) \
  static const ::arfds::BlockRegistrar arfds_registrar_##ID{                             \
      ::arfds::BlockTypeInfo{TYPE, SUMMARY, PARAMS, INPUTS, OUTPUTS, FACTORY}};

// One class: the factory constructs it from the BlockSetup.
#define ARFDS_REGISTER_BLOCK(CLASS, TYPE, SUMMARY, PARAMS, INPUTS, OUTPUTS)               \
  ARFDS_REGISTER_BLOCK_FACTORY(CLASS, TYPE, SUMMARY, PARAMS, INPUTS, OUTPUTS,             \
                               [](::arfds::BlockSetup& s) -> std::unique_ptr<::arfds::Block> { \
                                 return std::make_unique<CLASS>(s);                       \
                               })

}  // namespace arfds
