// The computer algebra giving up on an input, told apart from everything else
// that can be thrown through it.
//
// GiNaC and CLN report an input they cannot handle with the standard exception
// classes: std::runtime_error (the heuristic gcd's "not an integer polynomial",
// CLN's runtime_exception and its floating-point overflows, std::range_error,
// std::overflow_error) and std::logic_error (std::invalid_argument from lsolve
// and the strict parser, std::domain_error and GiNaC::pole_error at a pole,
// std::out_of_range). A method that meets one has found nothing, and the next
// method is tried. What is never a give-up goes through: idapbc::InternalError
// (a bug, although a std::logic_error), idapbc::UserError (the spec is wrong,
// although a std::runtime_error), std::bad_alloc and every other std::exception
// that is neither (bad_optional_access, ...), and idapbc::Timeout (not a
// std::exception at all).
//
// Public: is_cas_give_up, and cas_attempt in two forms: cas_attempt(f) gives
// f()'s result or nothing, cas_attempt(f, on_give_up) gives f() or on_give_up(e).
#pragma once

#include <exception>
#include <optional>
#include <type_traits>
#include <utility>

namespace idapbc::expr {

// True if `e` is what GiNaC or CLN throw when they give up on an input (see above).
bool is_cas_give_up(const std::exception& e) noexcept;

// f(), or on_give_up(e) when the computer algebra gives up inside f with `e`;
// anything else propagates unchanged.
template <class F, class G>
std::invoke_result_t<F&> cas_attempt(F&& f, G&& on_give_up) {
  try {
    return f();
  } catch (const std::exception& e) {  // the one catch of its kind: sorted by is_cas_give_up
    if (!is_cas_give_up(e)) throw;
    return on_give_up(e);
  }
}

namespace detail {
template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};
}  // namespace detail

// f(), or nothing when the computer algebra gives up inside it: std::optional of
// f's result; f's own optional if it returns one (a give-up is one more way of
// finding nothing); for a void f, whether it ran to the end.
template <class F>
auto cas_attempt(F&& f) {
  using R = std::remove_cvref_t<std::invoke_result_t<F&>>;
  if constexpr (std::is_void_v<R>) {
    return cas_attempt([&] { f(); return true; }, [](const std::exception&) { return false; });
  } else {
    using O = std::conditional_t<detail::is_optional<R>::value, R, std::optional<R>>;
    return cas_attempt([&]() -> O { return f(); }, [](const std::exception&) -> O { return std::nullopt; });
  }
}

}  // namespace idapbc::expr
