#pragma once
/// \file
/// Owning handles of SUNDIALS 6 objects (a context, vectors, matrices, linear solvers, ARKStep
/// memory), so that a constructor that throws halfway frees what it made. The context must be
/// declared before (and so destroyed after) everything made from it. Not real-time safe
/// (creation); destruction and get() are.

#include <arkode/arkode_arkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include <memory>
#include <stdexcept>

namespace aar::sundials {

/// Frees a SUNContext.
struct ContextDeleter {
  void operator()(SUNContext c) const noexcept { SUNContext_Free(&c); }
};
/// Destroys an N_Vector.
struct VectorDeleter {
  void operator()(N_Vector v) const noexcept { N_VDestroy(v); }
};
/// Destroys a SUNMatrix.
struct MatrixDeleter {
  void operator()(SUNMatrix m) const noexcept { SUNMatDestroy(m); }
};
/// Frees a SUNLinearSolver.
struct LinearSolverDeleter {
  void operator()(SUNLinearSolver s) const noexcept { SUNLinSolFree(s); }
};
/// Frees ARKStep memory.
struct ArkStepDeleter {
  void operator()(void* mem) const noexcept { ARKStepFree(&mem); }
};

/// An owned SUNContext.
using Context = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
/// An owned N_Vector.
using Vector = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
/// An owned SUNMatrix.
using Matrix = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
/// An owned SUNLinearSolver.
using LinearSolver = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverDeleter>;
/// Owned ARKStep memory.
using ArkStep = std::unique_ptr<void, ArkStepDeleter>;

/// A new context; throws std::runtime_error when SUNDIALS cannot make one.
inline Context MakeContext() {
  SUNContext c = nullptr;
  if (SUNContext_Create(nullptr, &c) != 0 || c == nullptr) {
    throw std::runtime_error("SUNContext_Create failed");
  }
  return Context(c);
}

/// `handle` if it is not null; otherwise throws std::runtime_error naming `what`.
template <class Handle>
Handle Checked(Handle handle, const char* what) {
  if (handle == nullptr) throw std::runtime_error(std::string("SUNDIALS: cannot create ") + what);
  return handle;
}

}  // namespace aar::sundials
