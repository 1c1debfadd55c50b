#include "util/ImageFile.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <memory>

namespace cov {

namespace {

// libpng reports a broken file by calling this, which must not return: back to the setjmp
// of decodeGrey. Its messages are not printed: the caller names the file in its own error.
[[noreturn]] void onPngError(png_structp png, png_const_charp) { png_longjmp(png, 1); }
void onPngWarning(png_structp, png_const_charp) {}

// Decodes the open PNG file f into img (8-bit grey); false on an error of the file. libpng's
// errors longjmp back to the setjmp below, so this frame holds nothing with a destructor and
// writes the rows one at a time (no row-pointer array to lose).
bool decodeGrey(std::FILE* f, cv::Mat& img) {
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, onPngError, onPngWarning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, f);
  png_read_info(png, info);
  const png_byte colour = png_get_color_type(png, info);
  const png_byte depth = png_get_bit_depth(png, info);
  // The transformations IMREAD_GRAYSCALE asks of libpng: one byte of grey per pixel.
  if (depth == 16) png_set_strip_16(png);
  if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if ((colour & PNG_COLOR_MASK_COLOR) == 0 && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if ((colour & PNG_COLOR_MASK_ALPHA) != 0) png_set_strip_alpha(png);
  if ((colour & PNG_COLOR_MASK_COLOR) != 0) png_set_rgb_to_gray(png, 1, 0.299, 0.587);
  const int passes = png_set_interlace_handling(png);  // 7 for Adam7, else 1
  png_read_update_info(png, info);
  const auto height = static_cast<int>(png_get_image_height(png, info));
  const auto width = static_cast<int>(png_get_image_width(png, info));
  if (png_get_rowbytes(png, info) != static_cast<png_size_t>(width)) png_longjmp(png, 1);
  img.create(height, width, CV_8UC1);
  for (int pass = 0; pass < passes; ++pass)
    for (int y = 0; y < height; ++y) png_read_row(png, img.ptr<png_byte>(y), nullptr);
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

cv::Mat readGreyImage(const std::string& path) {
  const std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  cv::Mat img;
  if (!f || !decodeGrey(f.get(), img)) return {};
  return img;
}

}  // namespace cov
