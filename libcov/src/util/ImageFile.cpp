#include "util/ImageFile.h"

#include <dlfcn.h>

#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <type_traits>

namespace cov {

namespace {
using Imread = cv::Mat (*)(const std::string&, int);
// The one cv::imread of the headers this was compiled with; its symbol below is its
// Itanium C++ ABI name (decltype does not evaluate, so nothing here links the library).
static_assert(std::is_same_v<decltype(&cv::imread), Imread>, "cv::imread changed its signature");
constexpr const char* kImreadSymbol =
    "_ZN2cv6imreadERKNSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEEEi";

Imread openImread() {
  // The soname of the imgcodecs the build found (CMake: TARGET_SONAME_FILE_NAME).
  void* lib = dlopen(COV_OPENCV_IMGCODECS_SONAME, RTLD_NOW | RTLD_LOCAL);
  if (!lib)
    throw std::runtime_error(std::string("cannot read images: ") + dlerror() +
                             " (Debian: apt-get install libopencv-imgcodecs406)");
  void* f = dlsym(lib, kImreadSymbol);
  if (!f)
    throw std::runtime_error(std::string("cannot read images: no cv::imread in ") +
                             COV_OPENCV_IMGCODECS_SONAME);
  return reinterpret_cast<Imread>(f);
}
}  // namespace

cv::Mat readGreyImage(const std::string& path) {
  static const Imread imread = openImread();  // once per process, thread-safe
  return imread(path, cv::IMREAD_GRAYSCALE);
}

}  // namespace cov
