// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_IO_WRITE_PNG_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_IO_WRITE_PNG_H

/// \file write_png.h
/// Saving an `Rgb_image` as a PNG file with libpng (link `PNG::PNG`).

#include <CGAL/Global_conformal_parameterization/draw_parameterization.h>

#include <png.h>

#include <cstring>
#include <string>

namespace CGAL {
namespace Global_conformal_parameterization {

/// \ingroup PkgGlobalConformalParameterizationPictures
/// Writes `image` to `path` as an 8-bit RGB PNG, through libpng's simplified
/// API, which reports failures (an unwritable path, a full disk) instead of
/// aborting, and removes a partly written file.
/// \param path the file to create or overwrite.
/// \param image the image; its `pixels` must hold `3 * width * height` bytes.
/// \param error set to the reason on failure, left unchanged on success.
/// \return `true` on success.
inline bool write_png(const std::string& path, const Rgb_image& image, std::string& error)
{
  if(image.width <= 0 || image.height <= 0 ||
     image.pixels.size() != 3 * std::size_t(image.width) * std::size_t(image.height))
  {
    error = "cannot write " + path + ": the image is empty or its pixel buffer does not match its size";
    return false;
  }
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  png.width = png_uint_32(image.width);
  png.height = png_uint_32(image.height);
  png.format = PNG_FORMAT_RGB;
  if(!png_image_write_to_file(&png, path.c_str(), 0, image.pixels.data(), png_int_32(3 * image.width), nullptr))
  {
    error = "cannot write " + path + ": " + png.message;
    png_image_free(&png);
    return false;
  }
  return true;
}

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_IO_WRITE_PNG_H
