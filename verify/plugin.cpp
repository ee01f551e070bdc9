#include "verify/plugin.hpp"

#include <dlfcn.h>

#include "input/input_error.hpp"

namespace demkit::verify {

demkit_law_params to_plugin_params(const input::TwoBodyBlock& b) {
  demkit_law_params p{};
  p.k1 = b.law.k1;
  p.k2 = b.law.k2;
  p.f0 = b.law.f0;
  p.kadh = b.law.kadh;
  p.n = b.law.n;
  p.chi = b.law.chi;
  p.e = b.law.e;
  p.kt = b.law.kt;
  p.mu = b.law.mu;
  p.mu_r = b.law.mu_r;
  if (b.law.friction_limit == "positive-normal")
    throw input::InputError(
        "friction_limit: \"positive-normal\" is a kit variant the plug-in ABI "
        "does not carry (a plug-in is judged with \"eq13\" or \"total-normal\")");
  p.friction_limit =
      b.law.friction_limit == "total-normal" ? DEMKIT_FRICTION_TOTAL_NORMAL : DEMKIT_FRICTION_EQ13;
  p.limit_force = b.law.limit_force ? 1 : 0;
  p.mass_star = b.mass_star;
  return p;
}

Plugin::Plugin(const std::string& path, const input::TwoBodyBlock& params) : path_(path) {
  // A path without '/' would make dlopen search the system library path; make it relative.
  const std::string open = path.find('/') == std::string::npos ? "./" + path : path;
  lib_ = dlopen(open.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!lib_) {
    const char* e = dlerror();
    throw input::InputError(path + ": cannot load plug-in: " + (e ? e : "dlopen failed"));
  }
  auto fail = [&](const std::string& what) {
    dlclose(lib_);
    lib_ = nullptr;
    throw input::InputError(path + ": " + what);
  };
  void* sym = dlsym(lib_, DEMKIT_PLUGIN_ENTRY_SYMBOL);
  if (!sym) fail("no symbol " DEMKIT_PLUGIN_ENTRY_SYMBOL " (not a demkit contact plug-in)");
  const auto entry = reinterpret_cast<demkit_contact_plugin_entry_fn>(sym);
  table_ = entry();
  if (!table_) fail(DEMKIT_PLUGIN_ENTRY_SYMBOL "() returned NULL");
  if (table_->abi_version != DEMKIT_PLUGIN_ABI_VERSION)
    fail("plug-in ABI version " + std::to_string(table_->abi_version) + ", this demkit supports " +
         std::to_string(DEMKIT_PLUGIN_ABI_VERSION) +
         " (rebuild it against include/demkit/contact_plugin.h)");
  if (table_->struct_size < sizeof(demkit_contact_plugin))
    fail("plug-in table has struct_size " + std::to_string(table_->struct_size) +
         ", expected >= " + std::to_string(sizeof(demkit_contact_plugin)));
  if (!table_->create || !table_->destroy || !table_->normal_force)
    fail("plug-in table lacks create, destroy or normal_force");
  const auto p = to_plugin_params(params);
  handle_ = table_->create(&p);
  if (!handle_) fail("create() refused the parameters");
}

Plugin::~Plugin() {
  if (handle_) table_->destroy(handle_);
  if (lib_) dlclose(lib_);
}

std::string Plugin::name() const {
  return table_->name ? table_->name : "(unnamed)";
}

double Plugin::normal_force(demkit_contact_state& s, double delta, double delta_dot,
                            double dt) const {
  return table_->normal_force(handle_, &s, delta, delta_dot, dt);
}

bool Plugin::tangential_force(demkit_contact_state& s, const double normal[3], const double v_t[3],
                              double dt, double f_t[3]) const {
  return table_->tangential_force(handle_, &s, normal, v_t, dt, f_t) == 0;
}

}  // namespace demkit::verify
