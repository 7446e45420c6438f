#pragma once
// An options struct whose type is chosen at run time: a plug-in's own section (a planner kind's
// `planner.tree` or `planner.frontier`), held by code that does not know the plug-in's type. It is
// itself an options struct (fields(V&), check), forwarding each visitor of options.h to the held
// struct's field list, so that reading, validation, the listing and setOption treat it as the struct
// it holds. Copies are deep: an options struct is a value.
//
//   core::AnyOptions any(NbvTreeOptions{});
//   any.as<NbvTreeOptions>().path_segments = 3;   // scx::Error when it holds another type
#include <memory>
#include <string>
#include <typeinfo>

#include "scx/core/error.h"
#include "scx/core/options.h"

namespace scx::core {

class AnyOptions {
 public:
  template <class O>
  explicit AnyOptions(O options) : held_(std::make_unique<Held<O>>(std::move(options))) {}
  AnyOptions(const AnyOptions& other) : held_(other.held_ ? other.held_->clone() : nullptr) {}
  AnyOptions& operator=(const AnyOptions& other) {
    if (this != &other) held_ = other.held_ ? other.held_->clone() : nullptr;
    return *this;
  }
  AnyOptions(AnyOptions&&) noexcept = default;
  AnyOptions& operator=(AnyOptions&&) noexcept = default;

  // The held struct, or nullptr when it is of another type.
  template <class O>
  O* get() {
    auto* held = dynamic_cast<Held<O>*>(held_.get());
    return held ? &held->options : nullptr;
  }
  template <class O>
  const O* get() const {
    return const_cast<AnyOptions*>(this)->get<O>();
  }
  template <class O>
  O& as() {
    O* o = get<O>();
    if (!o) throw Error(std::string("options of type ") + typeid(O).name() + " asked of options of another type");
    return *o;
  }
  template <class O>
  const O& as() const {
    return const_cast<AnyOptions*>(this)->as<O>();
  }

  template <class V>
  void fields(V& v) {
    held_->visit(v);
  }
  void check(const std::string& path) const { held_->check(path); }

 private:
  struct Base {
    virtual ~Base() = default;
    virtual std::unique_ptr<Base> clone() const = 0;
    virtual void visit(detail::Reader& v) = 0;
    virtual void visit(detail::Validator& v) = 0;
    virtual void visit(detail::Lister& v) = 0;
    virtual void check(const std::string& path) const = 0;
  };
  template <class O>
  struct Held final : Base {
    explicit Held(O o) : options(std::move(o)) {}
    std::unique_ptr<Base> clone() const override { return std::make_unique<Held>(options); }
    void visit(detail::Reader& v) override { options.fields(v); }
    void visit(detail::Validator& v) override { options.fields(v); }
    void visit(detail::Lister& v) override { options.fields(v); }
    void check(const std::string& path) const override {
      if constexpr (detail::HasCheck<O>::value) options.check(path);
    }
    O options;
  };
  std::unique_ptr<Base> held_;
};

}  // namespace scx::core
