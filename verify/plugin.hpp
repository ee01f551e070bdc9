// Loading a contact plug-in (include/demkit/contact_plugin.h): dlopen, the entry symbol, the
// ABI version check, and one handle per parameter set. Every failure is a input::InputError
// naming the library and the rule (bad input: exit 2).
#pragma once

#include <memory>
#include <string>

#include "demkit/contact_plugin.h"
#include "demkit/oracles/law.hpp"
#include "input/law_block.hpp"

namespace demkit::verify {

class Plugin {
public:
  // Opens LIB and checks the ABI; creates a handle for `params`.
  Plugin(const std::string& path, const input::TwoBodyBlock& params);
  ~Plugin();
  Plugin(const Plugin&) = delete;
  Plugin& operator=(const Plugin&) = delete;

  const std::string& path() const { return path_; }
  std::string name() const;
  bool has_tangential() const { return table_->tangential_force != nullptr; }

  double normal_force(demkit_contact_state& s, double delta, double delta_dot, double dt) const;
  // Returns false when the plug-in reports an error.
  bool tangential_force(demkit_contact_state& s, const double normal[3], const double v_t[3],
                        double dt, double f_t[3]) const;

private:
  std::string path_;
  void* lib_ = nullptr;
  const demkit_contact_plugin* table_ = nullptr;
  void* handle_ = nullptr;
};

demkit_law_params to_plugin_params(const input::TwoBodyBlock& b);

}  // namespace demkit::verify
