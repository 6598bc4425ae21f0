// libFuzzer target: the solver's OBJ + MTL reader (radiosity::loadScene). The input is an OBJ,
// then, after a line "#--mtl--", the MTL it may name as `mtllib scene.mtl`. Every bad file must
// end in InputError (one line, FILE:LINE: what): any other exception, a crash, a hang or an
// out-of-bounds access is a defect.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <string_view>

#include "scene.h"

namespace {

const std::string& folder() {
  static const std::string made = [] {
    char name[] = "/tmp/scene-fuzzer-XXXXXX";
    if (!mkdtemp(name)) std::abort();
    return std::string(name);
  }();
  return made;
}

void put(const std::string& path, std::string_view text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(text.data(), static_cast<std::streamsize>(text.size()));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  constexpr std::string_view kSplit = "\n#--mtl--\n";
  const std::size_t split = input.find(kSplit);
  const std::string obj = folder() + "/scene.obj", mtl = folder() + "/scene.mtl";
  put(obj, input.substr(0, split));
  if (split == std::string_view::npos) {
    unlink(mtl.c_str());
  } else {
    put(mtl, input.substr(split + kSplit.size()));
  }
  try {
    radiosity::loadScene(obj);
  } catch (const radiosity::InputError&) {
  }
  return 0;
}
