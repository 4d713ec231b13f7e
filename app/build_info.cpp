// The build facts (build_info.h): version, build type, compiler and -march from the build's
// definitions (app/CMakeLists.txt), and the GNU build id read from the running program's notes.
#include "build_info.h"

#include <cstring>
#include <string>

#include <elf.h>
#include <link.h>

namespace oitref {

namespace {

// The GNU build id of the running program (the linker's hash of the binary, `readelf -n`), in
// hex; "" when it has none. It tells two builds of one version apart.
std::string buildId() {
    std::string id;
    dl_iterate_phdr(
        [](dl_phdr_info* info, std::size_t, void* out) {
            for (int k = 0; k < info->dlpi_phnum; ++k) {
                const ElfW(Phdr)& segment = info->dlpi_phdr[k];
                if (segment.p_type != PT_NOTE) continue;
                const char* at = reinterpret_cast<const char*>(info->dlpi_addr + segment.p_vaddr);
                const char* const end = at + segment.p_memsz;
                while (at + sizeof(ElfW(Nhdr)) <= end) {
                    const auto* note = reinterpret_cast<const ElfW(Nhdr)*>(at);
                    const char* const name = at + sizeof(ElfW(Nhdr));
                    const char* const desc = name + ((note->n_namesz + 3) & ~3u);
                    if (note->n_type == NT_GNU_BUILD_ID && note->n_namesz == 4 &&
                        std::memcmp(name, "GNU", 4) == 0) {
                        std::string& hex = *static_cast<std::string*>(out);
                        for (unsigned i = 0; i < note->n_descsz; ++i) {
                            static const char* const kDigits = "0123456789abcdef";
                            const unsigned char b = static_cast<unsigned char>(desc[i]);
                            hex += kDigits[b >> 4];
                            hex += kDigits[b & 15];
                        }
                        return 1;
                    }
                    at = desc + ((note->n_descsz + 3) & ~3u);
                }
            }
            return 1;  // the first object is the program itself: stop there
        },
        &id);
    return id;
}

}  // namespace

nlohmann::json buildJson() {
    // arch: the -march the build chose (cmake/Flags.cmake), empty for the compiler's baseline.
    static const std::string id = buildId();
    return {{"version", OITREF_VERSION},
            {"build_type", OITREF_BUILD_TYPE},
            {"compiler", __VERSION__},
            {"arch", OITREF_ARCH_FLAGS},
            {"build_id", id}};
}

}  // namespace oitref
