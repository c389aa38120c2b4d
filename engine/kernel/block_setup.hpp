// What a block's constructor uses to declare itself: ports, parameters, state
// and work area. The diagram loader hands one BlockSetup to each block it
// creates; every name is resolved to an index here, at load.
//
// Errors: every method that reads the block's YAML reports problems with
// BlockSetup::fail(), which throws LoadError naming file:line:column and the
// block's path.
#pragma once

#include "engine/kernel/yaml_tree.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <typeinfo>
#include <utility>
#include <vector>

#include "engine/kernel/block.hpp"
#include "engine/kernel/error.hpp"
#include "engine/kernel/param_doc.hpp"
#include "engine/kernel/signal.hpp"

namespace arfds {

class Block;
class DiagramBuilder;

// The name in `names` nearest to `given` (a misspelling: edit distance at most about a
// third of its length), or "" when none is near.
std::string nearest_name(const std::string& given, const std::vector<std::string>& names);

class BlockSetup {
 public:
  BlockSetup(DiagramBuilder& b, const YamlNode& node, std::string path, std::string type,
             std::string file, const std::vector<ParamDoc>& declared);

  // ---- ports -----------------------------------------------------------
  // A named input port, connected in YAML under `inputs:` (map form
  // `{port: signal}`, or list form in the order the block declares ports).
  // `feedthrough` false means output() does not read it (only derivatives()
  // or update() do), which breaks algebraic loops.
  std::uint32_t input(const std::string& port, SigType type = SigType::Real,
                      bool feedthrough = true);
  // Optional input: returns nullopt when the YAML does not connect it.
  std::optional<std::uint32_t> optional_input(const std::string& port,
                                              SigType type = SigType::Real,
                                              bool feedthrough = true);
  // An input whose signal must carry `unit` (when the signal declares one):
  // connecting a deg signal to a rad port is a load error.
  std::uint32_t input_unit(const std::string& port, const std::string& unit,
                           SigType type = SigType::Real, bool feedthrough = true);
  // Variadic inputs (sum, product, logic): every entry of a list-form
  // `inputs:`, at least `min_count`.
  std::vector<std::uint32_t> input_list(std::size_t min_count, SigType type = SigType::Real,
                                        bool feedthrough = true);
  // A named output port; its signal is `<block path>.<port>`; a block's first
  // output may also be referred to by the block path alone.
  std::uint32_t output(const std::string& port, SigType type = SigType::Real,
                       const std::string& unit = "");

  // ---- parameters --------------------------------------------------------
  // Every parameter is declared once, in the block's registration (ARFDS_REGISTER_BLOCK's
  // ParamDoc list, engine/kernel/param_doc.hpp): its unit, meaning, type and default come from
  // there. Reading a name the table does not declare, or as another type, throws
  // std::logic_error naming the block type and the parameter (a bug in the block).
  //
  // A run parameter (pd::run): YAML gives a number, or the name of a run parameter
  // (e.g. `GCNB`, declared under a diagram's `parameters:`). A literal becomes
  // the run parameter `<block path>.<key>`, so every block parameter can be
  // set by name from a scenario. Returns the parameter id.
  std::uint32_t param(const std::string& key);
  // A run parameter declared with pd::run_from: the default the block found at load.
  std::uint32_t param(const std::string& key, double load_default);
  // Load-time constants: structural choices (NTERM, a form name, breakpoint
  // arrays) that shape the block and cannot change between runs.
  double constant(const std::string& key);    // pd::real or pd::integer
  bool flag(const std::string& key);          // pd::boolean: true/false (or 1/0)
  std::string text(const std::string& key);   // pd::text or pd::path
  std::vector<double> reals(const std::string& key);  // pd::reals
  // pd::structured: the YAML value as given (undefined when absent and not required).
  YamlNode structured(const std::string& key);
  // Whether the YAML gives the (declared) parameter.
  bool has(const std::string& key) const;
  // A file named relative to the diagram file that declares the block.
  std::filesystem::path resolve_path(const std::string& relative) const;
  // A YAML data file (a vehicle file), parsed once per diagram load however many blocks
  // read it, in both walks. A missing file, one over the size limit or a syntax error
  // throws LoadError at the file's own line.
  const YamlNode& yaml_file(const std::filesystem::path& file);

  // ---- data shared between blocks --------------------------------------------
  // An immutable object loaded from files (a vehicle's aerodynamic data base, its
  // constants), made by make() once per diagram load for every block that asks for it
  // with the same type and key -- and for both of the builder's walks, which construct
  // every block twice. A make() that throws keeps nothing: the next block asks again,
  // so each block reports the failure in its own words.
  template <class T, class F>
  std::shared_ptr<const T> shared(const std::string& key, F&& make) {
    const std::string k = std::string(typeid(T).name()) + '\n' + key;
    if (std::shared_ptr<const void> p = find_shared(k)) return std::static_pointer_cast<const T>(p);
    std::shared_ptr<const T> v = std::make_shared<const T>(std::forward<F>(make)());
    keep_shared(k, v);
    return v;
  }

  // ---- state and work area ----------------------------------------------
  void continuous_states(std::size_t n);
  template <class T>
  void work() {
    static_assert(std::is_trivially_copyable_v<T>, "work areas must be trivially copyable");
    reserve_work(sizeof(T), alignof(T));
    work_type_ = &typeid(T);
  }
  void uses_update() { uses_update_ = true; }
  // A block that overrides Block::sample declares it here (this implies uses_update): the
  // end of each major pass calls sample() only on blocks that declared it.
  void uses_sample() { uses_update_ = uses_sample_ = true; }
  // What output() reads besides inputs and parameters (engine/kernel/block.hpp); the
  // default, Anything, is always safe. Blocks with continuous state stay Anything.
  void output_depends_on(OutputDependence d) { dependence_ = d; }
  // The block keeps one per-run object of type T (Block::set_object in init(),
  // Block::object<T>()).
  template <class T>
  void per_run_object() {
    per_run_object_ = true;
    object_type_ = &typeid(T);
  }

  // Throw a LoadError about this block, at the block's YAML location (or
  // at `where` when given).
  [[noreturn]] void fail(const std::string& message) const;
  [[noreturn]] void fail(const YamlNode& where, const std::string& message) const;

  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  const YamlNode& node() const { return node_; }
  bool discovering() const;  // true during the builder's first walk (inputs not yet resolved)

  // Called by the builder after construction.
  void finish(Block& block);
  // The run parameters the block asked for, in order (the builder keeps them for
  // Simulation's common-subexpression check).
  const std::vector<std::uint32_t>& param_ids() const { return param_ids_; }

 private:
  void reserve_work(std::size_t bytes, std::size_t align);
  std::shared_ptr<const void> find_shared(const std::string& key) const;
  void keep_shared(const std::string& key, std::shared_ptr<const void> v);
  YamlNode lookup_param(const std::string& key) const;
  // The declaration of `key` (throws std::logic_error when there is none or it is not
  // of one of `types`); marks the parameter read.
  const ParamDoc& declared(const std::string& key, std::initializer_list<ParamType> types,
                           const char* reader);
  std::uint32_t connect(const std::string& port, const YamlNode& ref, SigType type,
                        bool feedthrough);

  DiagramBuilder& builder_;
  YamlNode node_;
  std::string path_;
  std::string type_;
  std::string file_;
  std::size_t n_cstate_ = 0;
  std::size_t work_bytes_ = 0;
  std::size_t work_align_ = 1;
  std::vector<std::uint32_t> param_ids_;
  bool uses_update_ = false;
  bool uses_sample_ = false;
  OutputDependence dependence_ = OutputDependence::Anything;
  const std::vector<ParamDoc>& declared_;
  bool per_run_object_ = false;
  const std::type_info* work_type_ = nullptr;
  const std::type_info* object_type_ = nullptr;
  std::string pending_unit_;
  std::size_t next_list_index_ = 0;
  std::vector<std::string> declared_ports_;
  std::vector<std::string> used_params_;
};

}  // namespace arfds
