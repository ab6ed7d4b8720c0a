#include "infosched/plugin/build_identity.hpp"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <vector>

#include <boost/dll/runtime_symbol_info.hpp>

#include "infosched/errors.hpp"

namespace infosched {

std::string file_digest(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot read " + file.string() + " to tell which build it is");
  std::uint64_t h = 1469598103934665603ull;
  std::vector<char> block(1 << 16);
  while (in) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    const std::streamsize got = in.gcount();
    for (std::streamsize i = 0; i < got; ++i) {
      h ^= static_cast<unsigned char>(block[static_cast<std::size_t>(i)]);
      h *= 1099511628211ull;
    }
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

std::filesystem::path core_library_file() { return boost::dll::this_line_location().string(); }

}  // namespace infosched
