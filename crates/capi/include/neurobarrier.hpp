// neurobarrier.hpp: header-only C++17 wrapper of the neurobarrier C ABI
// (neurobarrier.h). Hand-written (not generated).
//
// * neurobarrier::Controller owns an NbController* (RAII: move-only, destroyed
//   in the destructor).
// * No exceptions anywhere: every call is noexcept and returns a
//   neurobarrier::Status (the C NbStatus), so step() can sit in a real-time
//   update() (ros2_control, libfranka) that must neither throw nor allocate.
//   Messages: neurobarrier::last_error() (per thread).
// * Arrays are passed as neurobarrier::Span<T> (pointer + length), built from a
//   std::vector, std::array, a C array, any container with data()/size(), or
//   (C++20) a std::span. Lengths are checked by the library, not trusted.
//
// Units: rad, rad/s, rad/s^2, N*m, s; joint order: the scenario model's
// (Controller::joint_name).
#ifndef NEUROBARRIER_HPP
#define NEUROBARRIER_HPP

#include <cstddef>
#include <initializer_list>
#include <type_traits>
#include <utility>

#if defined(__has_include)
#if __has_include(<version>)
#include <version>
#endif
#endif
#if defined(__cpp_lib_span) && __cpp_lib_span >= 202002L
#include <span>
#define NEUROBARRIER_HAS_STD_SPAN 1
#endif

#include "neurobarrier.h"

namespace neurobarrier {

/// The C status codes (NB_STATUS_OK == 0).
using Status = NbStatus;

/// The name of a status, e.g. "NB_STATUS_BARRIER" (static string).
inline const char *status_name(Status s) noexcept { return nb_status_name(static_cast<int32_t>(s)); }

/// This thread's last error message ("" if none); valid until the next failing call.
inline const char *last_error() noexcept { return nb_last_error(); }

/// The library version string.
inline const char *version() noexcept { return nb_version(); }

/// A non-owning view of `size` contiguous elements (std::span's subset this
/// API needs; converts from std::span under C++20).
template <class T>
class Span {
  public:
    constexpr Span() noexcept = default;
    constexpr Span(T *data, std::size_t size) noexcept : data_(data), size_(size) {}
    template <std::size_t N>
    constexpr Span(T (&a)[N]) noexcept : data_(a), size_(N) {}
    /// Any contiguous container with data() and size() (std::vector, std::array, Eigen vectors).
    template <class C, class = std::enable_if_t<std::is_convertible_v<
                           decltype(std::declval<C &>().data()), T *>>,
              class = decltype(std::declval<C &>().size())>
    constexpr Span(C &c) noexcept : data_(c.data()), size_(static_cast<std::size_t>(c.size())) {}
#ifdef NEUROBARRIER_HAS_STD_SPAN
    template <class U, std::size_t E, class = std::enable_if_t<std::is_convertible_v<U *, T *>>>
    constexpr Span(std::span<U, E> s) noexcept : data_(s.data()), size_(s.size()) {}
#endif
    constexpr T *data() const noexcept { return data_; }
    constexpr std::size_t size() const noexcept { return size_; }

  private:
    T *data_ = nullptr;
    std::size_t size_ = 0;
};

/// The controller of one scenario. Create in a non-real-time phase
/// (on_configure); step() and adapt() are allocation-free and noexcept.
class Controller {
  public:
    /// An empty controller (operator bool is false; every call returns NB_STATUS_NULL_POINTER).
    Controller() noexcept = default;

    /// Creates from a scenario file; `*status` (if given) receives the outcome.
    static Controller from_path(const char *path, Status *status = nullptr) noexcept {
        Controller c;
        Status s = nb_controller_create_from_path(path, &c.ptr_);
        if (status) *status = s;
        return c;
    }

    /// Creates from scenario TOML text; `base_dir` resolves the URDF (nullptr: cwd).
    static Controller from_toml(const char *toml, const char *base_dir = nullptr,
                                Status *status = nullptr) noexcept {
        Controller c;
        Status s = nb_controller_create_from_toml(toml, base_dir, &c.ptr_);
        if (status) *status = s;
        return c;
    }

    Controller(const Controller &) = delete;
    Controller &operator=(const Controller &) = delete;
    Controller(Controller &&o) noexcept : ptr_(std::exchange(o.ptr_, nullptr)) {}
    Controller &operator=(Controller &&o) noexcept {
        if (this != &o) {
            nb_controller_destroy(ptr_);
            ptr_ = std::exchange(o.ptr_, nullptr);
        }
        return *this;
    }
    ~Controller() { nb_controller_destroy(ptr_); }

    /// True when the controller holds a handle.
    explicit operator bool() const noexcept { return ptr_ != nullptr; }
    /// The C handle (still owned by this object).
    NbController *get() const noexcept { return ptr_; }

    /// Number of joints n (0 when empty).
    std::size_t dof() const noexcept { return nb_controller_dof(ptr_); }
    /// Network nodes (0 without a network).
    std::size_t num_nodes() const noexcept { return nb_controller_num_nodes(ptr_); }
    /// Scenario controller period (s).
    double period() const noexcept { return nb_controller_period(ptr_); }
    /// Law name, e.g. "iblf" (nullptr when empty).
    const char *law() const noexcept { return nb_controller_law(ptr_); }
    /// Name of joint i in the scenario model, nullptr if i >= dof().
    const char *joint_name(std::size_t i) const noexcept { return nb_controller_joint_name(ptr_, i); }

    /// Torque tau (N*m) from q (rad), dq (rad/s) and the reference qd (rad),
    /// dqd (rad/s), ddqd (rad/s^2); every span must have dof() entries (the
    /// library checks), tau is written only on NB_STATUS_OK. Allocation-free.
    Status step(Span<const double> q, Span<const double> dq, Span<const double> qd,
                Span<const double> dqd, Span<const double> ddqd, Span<double> tau) noexcept {
        // Each span must have dof() entries; the first that does not is
        // passed as n, so the library reports NB_STATUS_LENGTH (with its
        // message) before it reads any array.
        const std::size_t dof = this->dof();
        std::size_t n = dof;
        for (std::size_t len : {q.size(), dq.size(), qd.size(), dqd.size(), ddqd.size(), tau.size()})
            if (len != dof && n == dof) n = len;
        return nb_controller_step(ptr_, q.data(), dq.data(), qd.data(), dqd.data(), ddqd.data(), n,
                                  tau.data());
    }

    /// Adapts the weights over dt seconds with the last good step held. Allocation-free.
    Status adapt(double dt) noexcept { return nb_controller_adapt(ptr_, dt); }

    /// Rebuilds from the scenario (weights to W(0)). Allocates: not in update().
    Status reset() noexcept { return nb_controller_reset(ptr_); }

    /// Views of the last step's quantities (valid until the next step/reset).
    Status diagnostics(NbDiagnostics &out) const noexcept {
        return nb_controller_diagnostics(ptr_, &out);
    }

    /// Number of adaptive weights.
    std::size_t weights_len() const noexcept { return nb_controller_weights_len(ptr_); }
    /// Copies the weights (out.size() must be weights_len()).
    Status weights(Span<double> out) const noexcept {
        return nb_controller_get_weights(ptr_, out.data(), out.size());
    }
    /// Overwrites the weights (w.size() must be weights_len(), all finite).
    Status set_weights(Span<const double> w) noexcept {
        return nb_controller_set_weights(ptr_, w.data(), w.size());
    }
    /// Copies k_a (rad) and the barrier centre (rad) per joint (each dof() long).
    Status barrier(Span<double> ka, Span<double> centre) const noexcept {
        const std::size_t n = ka.size() == dof() ? centre.size() : ka.size();
        return nb_controller_barrier(ptr_, ka.data(), centre.data(), n);
    }

  private:
    NbController *ptr_ = nullptr;
};

}  // namespace neurobarrier

#endif  // NEUROBARRIER_HPP
