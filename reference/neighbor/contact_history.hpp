// The history of a set of contacts as one declared record: one flat array per field
// (structure of arrays, what the solver's kernels read), declared once as a list of field tags,
// and everything the solver does with history done here for every field at once:
//
//   carry(map)        at a neighbour-list rebuild: each field through HistoryMap (history.hpp)
//   reset(k)          at separation: every field of contact k back to its fresh value
//   copy_to(m, k, to) the threads' copies (owner mode): the fields a copy keeps (mirrored)
//   for_each_field    checkpoint read/write: every field in declaration order
//
// A field tag names the element type and whether a thread's copy of a shared pair keeps it:
//
//     struct Spring { using type = TangentialState; static constexpr bool mirrored = true; };
//     using PairHistory = ContactHistory<Normal, Spring, ...>;
//
// so a new history variable is one tag in the list. Fresh values are value-initialised
// (type{}: zeros). A field can be switched off (enable<F>(false): kept empty, not carried, reset
// or copied), for state a scene does not need (the tangential spring of a frictionless scene).
#pragma once

#include <cstddef>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <vector>

#include "reference/neighbor/history.hpp"

namespace demkit::ref {

template <class... Fields> class ContactHistory {
  template <class F> struct Column {
    using type = typename F::type;
    std::vector<type> values, scratch;
    bool on = true;
  };
  template <class F, class First, class... Rest> static constexpr std::size_t index_of() {
    if constexpr (std::is_same_v<F, First>)
      return 0;
    else
      return 1 + index_of<F, Rest...>();
  }

public:
  template <class F> using value_type = typename F::type;

  // Field F's array (one entry per contact).
  template <class F> std::vector<value_type<F>>& get() {
    return std::get<index_of<F, Fields...>()>(cols_).values;
  }
  template <class F> const std::vector<value_type<F>>& get() const {
    return std::get<index_of<F, Fields...>()>(cols_).values;
  }
  template <class F> value_type<F>* data() { return get<F>().data(); }
  template <class F> const value_type<F>* data() const { return get<F>().data(); }

  template <class F> void enable(bool on) {
    auto& c = std::get<index_of<F, Fields...>()>(cols_);
    c.on = on;
    if (!on) c.values.clear();
  }
  template <class F> bool enabled() const { return std::get<index_of<F, Fields...>()>(cols_).on; }
  // A thread's copy: the mirrored fields of those `of` has on, the others off.
  void enable_mirrored_of(const ContactHistory& of) {
    ((enable<Fields>(Fields::mirrored && of.template enabled<Fields>())), ...);
  }

  // Every field that is on: `n` fresh contacts.
  void assign(std::size_t n) {
    each([n](auto& c) { c.values.assign(n, typename std::decay_t<decltype(c)>::type{}); });
  }
  // Every field that is on: `n` contacts (new ones fresh).
  void resize(std::size_t n) {
    each([n](auto& c) { c.values.resize(n); });
  }
  // Every field that is on: `n` entries, i.e. sized for `n` contacts (checkpoint checks).
  bool sized(std::size_t n) const {
    bool ok = true;
    std::apply([&](const auto&... c) { ((ok = ok && (!c.on || c.values.size() == n)), ...); },
               cols_);
    return ok;
  }
  void clear() {
    each([](auto& c) { c.values.clear(); });
  }

  // After NeighborList::build() and map.match(): every field from the old list to the new one
  // (a pair not in the old list starts fresh).
  void carry(const HistoryMap& map) {
    each([&map](auto& c) {
      map.apply(c.values, c.scratch, typename std::decay_t<decltype(c)>::type{});
    });
  }

  // The contact has ended (SPEC §1: all its history is lost).
  void reset(std::size_t k) {
    each([k](auto& c) { c.values[k] = typename std::decay_t<decltype(c)>::type{}; });
  }

  // Entry k of every field this record has on, into entry `to` of `copy`'s same field (a
  // thread's copy of a shared pair: enable_mirrored_of).
  void copy_to(ContactHistory& copy, std::size_t k, std::size_t to) const {
    copy.each_with(*this,
                   [k, to](auto& mine, const auto& from) { mine.values[to] = from.values[k]; });
  }

  // visit(values) for every field in declaration order, whether on or off (an off field is
  // empty): the checkpoint's payload.
  template <class Visit> void for_each_field(Visit&& visit) {
    std::apply([&](auto&... c) { (visit(c.values), ...); }, cols_);
  }
  template <class Visit> void for_each_field(Visit&& visit) const {
    std::apply([&](const auto&... c) { (visit(c.values), ...); }, cols_);
  }

private:
  // f(column) for every field that is on.
  template <class Fn> void each(Fn&& f) {
    std::apply([&](auto&... c) { ((c.on ? f(c) : void()), ...); }, cols_);
  }
  // f(this column, other's column) for every field on here.
  template <class Fn> void each_with(const ContactHistory& other, Fn&& f) {
    each_with_impl(other, f, std::index_sequence_for<Fields...>{});
  }
  template <class Fn, std::size_t... I>
  void each_with_impl(const ContactHistory& other, Fn& f, std::index_sequence<I...>) {
    ((std::get<I>(cols_).on ? f(std::get<I>(cols_), std::get<I>(other.cols_)) : void()), ...);
  }

  std::tuple<Column<Fields>...> cols_;
};

}  // namespace demkit::ref
