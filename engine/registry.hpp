// The block type registry: YAML `type:` name -> factory, with the reference
// documentation that `arfds blocks` prints.
//
// Register a block type in its .cpp file:
//
//   ARFDS_REGISTER_BLOCK(Gain, "gain",
//       "y = k*u",
//       {{"k", "-", "gain", "required"}},      // parameters: name, unit, meaning, default
//       {"u"}, {"y"});                          // input and output ports
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace arfds {

class Block;
class BlockSetup;

struct ParamDoc {
  std::string name, unit, meaning, default_value;
};

struct BlockTypeInfo {
  std::string type;
  std::string summary;
  std::vector<ParamDoc> params;
  std::vector<std::string> inputs;
  std::vector<std::string> outputs;
  std::function<std::unique_ptr<Block>(BlockSetup&)> make;
};

class BlockRegistry {
 public:
  static BlockRegistry& instance();
  void add(BlockTypeInfo info);
  const BlockTypeInfo* find(const std::string& type) const;
  const std::map<std::string, BlockTypeInfo>& all() const { return types_; }

 private:
  std::map<std::string, BlockTypeInfo> types_;
};

struct BlockRegistrar {
  explicit BlockRegistrar(BlockTypeInfo info) { BlockRegistry::instance().add(std::move(info)); }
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
