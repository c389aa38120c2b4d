// Warnings from a diagram load: questionable, not wrong (an unstable transfer_function),
// so the load goes on. A block's constructor calls load_warning(); the builder gives each
// the place of the block being built and keeps them with the loaded diagram, and front
// ends print load_warnings(d): "file:line:col: warning: block 'p': message".
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace arfds {

class Diagram;

// From a block's constructor during a load (nothing outside one).
void load_warning(const std::string& message);

// The warnings the load of `d` gave (empty for a diagram built without any).
std::vector<std::string> load_warnings(const std::shared_ptr<const Diagram>& d);

// The builder's side: collects this thread's load_warning()s while it lives.
class LoadWarningSink {
 public:
  LoadWarningSink();
  ~LoadWarningSink();
  LoadWarningSink(const LoadWarningSink&) = delete;
  LoadWarningSink& operator=(const LoadWarningSink&) = delete;
  static LoadWarningSink* current();
  void block(std::string where, std::string path);  // the block being built, and its place
  void clear() { got_.clear(); }                    // a new pass over the same blocks
  void keep(const std::shared_ptr<const Diagram>& d) const;  // for load_warnings(d)

 private:
  friend void load_warning(const std::string& message);
  LoadWarningSink* prev_;
  std::string where_, path_;
  std::vector<std::string> got_;
};

}  // namespace arfds
