// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_SEQUENTIAL_SCOPE_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_SEQUENTIAL_SCOPE_H

namespace CGAL {
namespace Global_conformal_parameterization {

/// \ingroup PkgGlobalConformalParameterizationForms
///
/// While an object of this class lives, every call of the package made on the
/// thread that created it runs on that thread alone: no second thread is
/// started (validation, topology, residuals, distortion, CHOLMOD's two-thread
/// solves) and CHOLMOD's OpenMP loops run serially. The results are the same
/// bits as with the threads (tested). It is the package's counterpart of
/// CGAL's `CGAL::Sequential_tag`, as a scope rather than a template argument
/// so that it reaches every class and function, and the solver objects, without
/// a change of signature.
///
/// The switch belongs to the calling thread (a `thread_local` count): other
/// threads of the process are not affected, and scopes nest. OpenBLAS's own
/// worker threads, behind CHOLMOD, are not the package's: their number is
/// process-wide. Run OpenBLAS on one thread with the environment variable
/// `OPENBLAS_NUM_THREADS=1`, or let `Cholmod_supernodal_llt` set it for the
/// duration of its calls (`Process_wide_settings::openblas_threads`).
class Sequential_scope
{
public:
  /// Starts running the package's calls of this thread on this thread only.
  Sequential_scope() { ++depth(); }
  /// Ends this scope (the calls stay sequential while an enclosing one lives).
  ~Sequential_scope() { --depth(); }
  /// Not copyable: a scope is tied to its thread and its lifetime.
  Sequential_scope(const Sequential_scope&) = delete;
  /// Not copyable.
  Sequential_scope& operator=(const Sequential_scope&) = delete;

  /// True while a `Sequential_scope` lives on the calling thread.
  static bool is_active() { return depth() > 0; }

private:
  static int& depth()
  {
    static thread_local int scopes = 0;
    return scopes;
  }
};

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_SEQUENTIAL_SCOPE_H
