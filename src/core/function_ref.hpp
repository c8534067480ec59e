// FunctionRef<R(Args...)>: a non-owning reference to any callable (C++26's function_ref).
//
// It is two pointers, copied by value, and calls through one indirect call. The parallel
// skeletons take their bodies as FunctionRefs so that the task machinery behind them is
// compiled once, in core/parallel.cpp, instead of once per loop body in every includer.
// The callable must outlive the reference (pass temporaries only as call arguments).
#pragma once

#include <memory>
#include <type_traits>
#include <utility>

namespace strata {

template <class Signature>
class FunctionRef;

template <class R, class... Args>
class FunctionRef<R(Args...)> {
 public:
  template <class F>
    requires(!std::is_same_v<std::remove_cvref_t<F>, FunctionRef> && std::is_invocable_r_v<R, F&, Args...>)
  FunctionRef(F&& f) noexcept  // NOLINT(google-explicit-constructor): a reference converts implicitly
      : object_(const_cast<void*>(static_cast<const void*>(std::addressof(f)))),
        call_([](void* object, Args... args) -> R {
          return (*static_cast<std::remove_reference_t<F>*>(object))(std::forward<Args>(args)...);
        }) {}

  R operator()(Args... args) const { return call_(object_, std::forward<Args>(args)...); }

 private:
  void* object_;
  R (*call_)(void*, Args...);
};

}  // namespace strata
