#pragma once

// InlineFunction: a move-only type-erased callable that stores the target in a fixed inline
// buffer and never allocates. The event kernel stores one per pending event; std::function would
// heap-allocate for most captures and is copyable (so it demands copyable targets).

#include <cstddef>
#include <cstring>
#include <functional>
#include <new>
#include <type_traits>
#include <utility>

namespace vertisim::kernel {

template <class Signature, std::size_t Capacity = 48>
class InlineFunction;

/// Move-only callable with signature R(Args...) whose target lives in an inline buffer of
/// Capacity bytes (aligned for std::max_align_t).
///
/// Promises:
/// - never allocates: a target larger than Capacity (or over-aligned) is rejected at compile time;
/// - moving is noexcept (targets must be nothrow-move-constructible), so containers of
///   InlineFunction relocate without copies; a trivially copyable target is moved by a plain
///   memcpy of the buffer;
/// - a moved-from InlineFunction is empty;
/// - calling an empty InlineFunction throws std::bad_function_call.
///
/// sizeof(InlineFunction<Sig, 48>) is 64 bytes: one cache line.
template <class R, class... Args, std::size_t Capacity>
class InlineFunction<R(Args...), Capacity> {
 public:
  static constexpr std::size_t kCapacity = Capacity;
  static constexpr std::size_t kAlignment = alignof(std::max_align_t);

  InlineFunction() noexcept = default;
  InlineFunction(std::nullptr_t) noexcept {}  // NOLINT: implicit like std::function

  /// True if InlineFunction can hold a target of type F (besides InlineFunction itself).
  template <class F>
  static constexpr bool kAccepts = !std::is_same_v<std::remove_cvref_t<F>, InlineFunction> &&
                                   std::is_invocable_r_v<R, std::decay_t<F>&, Args...>;

  /// Stores a copy (or the moved value) of f. Implicit so that a lambda can be passed where an
  /// InlineFunction is expected.
  template <class F, std::enable_if_t<kAccepts<F>, int> = 0>
  InlineFunction(F&& f) {  // NOLINT: implicit on purpose
    construct(std::forward<F>(f));
  }

  /// Replaces the target with f, constructed in place: unlike `*this = InlineFunction(f)` there
  /// is no intermediate buffer copy. If constructing the target throws, this is left empty.
  template <class F, std::enable_if_t<kAccepts<F>, int> = 0>
  void assign(F&& f) {
    reset();
    construct(std::forward<F>(f));
  }

  /// Same as move assignment, so that generic code can assign() any callable.
  void assign(InlineFunction&& other) noexcept { *this = std::move(other); }

  InlineFunction(InlineFunction&& other) noexcept { take(other); }

  InlineFunction& operator=(InlineFunction&& other) noexcept {
    if (this != &other) {
      reset();
      take(other);
    }
    return *this;
  }

  InlineFunction& operator=(std::nullptr_t) noexcept {
    reset();
    return *this;
  }

  InlineFunction(const InlineFunction&) = delete;
  InlineFunction& operator=(const InlineFunction&) = delete;

  ~InlineFunction() { reset(); }

  /// True if a target is stored.
  explicit operator bool() const noexcept { return invoke_ != nullptr; }

  /// Calls the target. Throws std::bad_function_call if empty.
  R operator()(Args... args) {
    if (invoke_ == nullptr) throw std::bad_function_call();
    return invoke_(buffer_, std::forward<Args>(args)...);
  }

  /// Destroys the target, leaving this empty.
  void reset() noexcept {
    if (manage_ != nullptr) manage_(Operation::destroy, buffer_, nullptr);
    invoke_ = nullptr;
    manage_ = nullptr;
  }

 private:
  enum class Operation { move_and_destroy_source, destroy };
  using Invoker = R (*)(void*, Args&&...);
  using Manager = void (*)(Operation, void* self, void* source) noexcept;

  // Precondition: this is empty.
  template <class F>
  void construct(F&& f) {
    using Target = std::decay_t<F>;
    static_assert(sizeof(Target) <= Capacity,
                  "InlineFunction: the callable is larger than the inline buffer. Capture a "
                  "pointer or an index to the state instead of the state itself.");
    static_assert(alignof(Target) <= kAlignment,
                  "InlineFunction: the callable is over-aligned for the inline buffer.");
    static_assert(std::is_nothrow_move_constructible_v<Target>,
                  "InlineFunction: the callable must be nothrow move constructible.");
    if constexpr (std::is_pointer_v<Target> || std::is_member_pointer_v<Target>) {
      if (f == nullptr) return;  // a null function pointer makes an empty InlineFunction
    }
    ::new (static_cast<void*>(buffer_)) Target(std::forward<F>(f));
    invoke_ = &invoke_target<Target>;
    if constexpr (!(std::is_trivially_copyable_v<Target> &&
                    std::is_trivially_destructible_v<Target>)) {
      manage_ = &manage_target<Target>;
    }
  }

  template <class Target>
  static R invoke_target(void* storage, Args&&... args) {
    return std::invoke(*std::launder(static_cast<Target*>(storage)), std::forward<Args>(args)...);
  }

  template <class Target>
  static void manage_target(Operation op, void* self, void* source) noexcept {
    if (op == Operation::move_and_destroy_source) {
      Target* from = std::launder(static_cast<Target*>(source));
      ::new (self) Target(std::move(*from));
      from->~Target();
    } else {
      std::launder(static_cast<Target*>(self))->~Target();
    }
  }

  // Precondition: this is empty.
  void take(InlineFunction& other) noexcept {
    if (other.manage_ != nullptr) {
      other.manage_(Operation::move_and_destroy_source, buffer_, other.buffer_);
    } else if (other.invoke_ != nullptr) {
      // Trivially copyable target: relocating it is copying its bytes.
      std::memcpy(buffer_, other.buffer_, Capacity);
    }
    invoke_ = other.invoke_;
    manage_ = other.manage_;
    other.invoke_ = nullptr;
    other.manage_ = nullptr;
  }

  alignas(kAlignment) unsigned char buffer_[Capacity];
  Invoker invoke_ = nullptr;
  Manager manage_ = nullptr;  // null for trivially copyable targets (and when empty)
};

}  // namespace vertisim::kernel
