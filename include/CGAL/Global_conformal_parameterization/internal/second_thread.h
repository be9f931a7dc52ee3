// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_SECOND_THREAD_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_SECOND_THREAD_H

#include <CGAL/Global_conformal_parameterization/Sequential_scope.h>

#include <chrono>
#include <future>
#include <system_error>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

// Starts `task` on a second thread and returns its future. Where the system
// refuses a thread (std::async then throws std::system_error: a limit on
// processes or on the address space, which the thread's stack must fit in),
// the task runs when its result is asked for instead: the same result, only
// later, and no exception leaves the library. `task` is copied to the thread,
// so it should capture by reference. Under a `Sequential_scope` the task
// runs in get() as well.
template <class Task>
std::future<std::invoke_result_t<Task&> > start_beside(Task task)
{
  if(Sequential_scope::is_active())
    return std::async(std::launch::deferred, std::move(task));
  try
  {
    return std::async(std::launch::async, task);
  }
  catch(const std::system_error&)
  {
    return std::async(std::launch::deferred, std::move(task));
  }
}

// True if `future` holds a task that start_beside() could not start on a
// thread (it will run in the caller's get()).
template <class T>
bool is_deferred(const std::future<T>& future)
{
  return future.wait_for(std::chrono::seconds(0)) == std::future_status::deferred;
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_SECOND_THREAD_H
