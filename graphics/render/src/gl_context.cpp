#include "gl_context.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

#include <vca/common/log.hpp>

namespace vca::render::detail {

namespace {

namespace fs = std::filesystem;

constexpr const char* kModuleFile = "libvca_render_gl.so";

struct LoadedModule {
  CreateGlDevice create = nullptr;
  std::string path;
  std::string error;  // why it could not be loaded (every path tried)
};

fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path{} : exe.parent_path();
}

// Where the module is looked for, first match wins:
//   $VCA_RENDER_GL_MODULE (a file; to run an installed vca against another build of the module),
//   next to the executable, ../lib/vca/ from the executable (the install layout, see
//   graphics/render/CMakeLists.txt), and the build tree's module (VCA_RENDER_GL_BUILD_PATH, so
//   that tests and benchmarks of any folder of the build find it).
std::vector<fs::path> candidate_paths() {
  std::vector<fs::path> out;
  if (const char* env = std::getenv("VCA_RENDER_GL_MODULE"); env && *env) out.emplace_back(env);
  if (const fs::path dir = executable_dir(); !dir.empty()) {
    out.push_back(dir / kModuleFile);
    out.push_back(dir / ".." / "lib" / "vca" / kModuleFile);
  }
#ifdef VCA_RENDER_GL_BUILD_PATH
  out.emplace_back(VCA_RENDER_GL_BUILD_PATH);
#endif
  return out;
}

// dlopen once per process; the module is never closed (OSMesa keeps per-process state).
const LoadedModule& loaded_module() {
  static LoadedModule m;
  static std::once_flag once;
  std::call_once(once, [] {
    std::string tried;
    for (const fs::path& p : candidate_paths()) {
      std::error_code ec;
      if (!fs::is_regular_file(p, ec)) {
        tried += fmt::format("\n  {}: not found", p.string());
        continue;
      }
      void* handle = ::dlopen(p.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!handle) {
        tried += fmt::format("\n  {}: {}", p.string(), ::dlerror());
        continue;
      }
      void* sym = ::dlsym(handle, kCreateGlDeviceSymbol);
      if (!sym) {
        tried += fmt::format("\n  {}: no symbol {}", p.string(), kCreateGlDeviceSymbol);
        continue;
      }
      static_assert(sizeof(CreateGlDevice) == sizeof(void*));
      std::memcpy(&m.create, &sym, sizeof sym);  // dlsym's object pointer as the function pointer it is
      m.path = p.string();
      common::log::debug("render: OpenGL back end {}", m.path);
      return;
    }
    m.error = fmt::format("render: cannot load the OpenGL back end {} (OSMesa, libosmesa6); tried:{}", kModuleFile, tried);
  });
  return m;
}

}  // namespace

GlContext::GlContext() = default;
GlContext::~GlContext() = default;

std::unique_ptr<GlCanvas> GlContext::begin(int w, int h) {
  if (!device_) {
    const LoadedModule& m = loaded_module();
    if (!m.create) throw std::runtime_error(m.error);
    device_.reset(m.create());
  }
  const std::size_t n = static_cast<std::size_t>(w) * h * 4;
  if (buffer_.size() != n) {
    buffer_.clear();
    buffer_.shrink_to_fit();
    buffer_.resize(n);
  }
  return device_->begin(buffer_.data(), w, h);
}


}  // namespace vca::render::detail
