// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_LARGE_ARRAYS_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_LARGE_ARRAYS_H

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

// Fresh memory is paid for page by page when first written: the kernel
// faults in and zeroes each 4 KiB page. On a million-face mesh the package's
// arrays span a few hundred MB, i.e. some 10^5 faults; on virtual machines a
// fault can cost 10 us (measured on the 2-core benchmark VM, see the manual's
// Performance section), more than the work done on the page. Arrays of at
// least `large_array_bytes` are therefore advised for transparent huge pages
// before their first write, which makes one fault per 2 MiB. Where the kernel
// has transparent huge pages off (or "always" on), or off Linux, the advice
// changes nothing.
constexpr std::size_t huge_page_bytes = std::size_t(1) << 21;
constexpr std::size_t large_array_bytes = 2 * huge_page_bytes;

// Advises the whole 2 MiB-aligned pages inside [data, data + bytes).
inline void advise_huge_pages(const void* data, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if(data == nullptr || bytes < large_array_bytes)
    return;
  const std::uintptr_t begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + huge_page_bytes - 1) & ~std::uintptr_t(huge_page_bytes - 1);
  const std::uintptr_t last = (begin + bytes) & ~std::uintptr_t(huge_page_bytes - 1);
  if(last > first)
    (void)madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE); // advice only: failure is harmless
#else
  (void)data;
  (void)bytes;
#endif
}

// v.reserve(n), with new storage advised for huge pages before it is touched.
template <class T, class Allocator>
void reserve_large(std::vector<T, Allocator>& v, std::size_t n)
{
  if(v.capacity() >= n)
    return;
  v.reserve(n);
  advise_huge_pages(v.data() + v.size(), (v.capacity() - v.size()) * sizeof(T));
}

// v.assign(n, value) (v.resize(n) for the default value), on storage advised
// for huge pages when it is new.
template <class T, class Allocator>
void assign_large(std::vector<T, Allocator>& v, std::size_t n, const T& value = T())
{
  if(v.capacity() < n)
  {
    std::vector<T, Allocator>().swap(v); // no copy of the old values into the new storage
    reserve_large(v, n);
  }
  v.assign(n, value);
}

// A vector of n copies of `value` on storage advised for huge pages.
template <class T>
std::vector<T> large_vector(std::size_t n, const T& value = T())
{
  std::vector<T> v;
  assign_large(v, n, value);
  return v;
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_LARGE_ARRAYS_H
