// The files `oitref validate --out` writes: each one's name recorded under its role in a results
// map (validate_results.h) and where to write it in the staging folder; nothing without --out.
#pragma once

#include "perceptual.h"
#include "ssim.h"
#include "staged_output.h"

#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace oitref {

class OutputFiles {
public:
    // Without --out (`staged` empty), add() records nothing and gives no path.
    explicit OutputFiles(std::optional<StagedOutput>& staged) : staged_(staged) {}
    // The path to write the file `name` at, recorded as `role` in `files`.
    std::optional<std::filesystem::path> add(std::map<std::string, std::string>& files,
                                             const std::string& role, const std::string& name) {
        if (!staged_) return std::nullopt;
        files[role] = name;
        return staged_->path(name);
    }

private:
    std::optional<StagedOutput>& staged_;
};

// The SSIM and FLIP heat maps of a comparison, recorded under their roles; none for SSIM where
// it does not apply (an image under its window).
inline PerceptualMaps perceptualMaps(OutputFiles& files, std::map<std::string, std::string>& roles,
                                     const std::string& stem, int width, int height) {
    PerceptualMaps maps;
    if (ssimApplies(width, height)) maps.ssim = files.add(roles, "ssim", stem + ".ssim.png");
    maps.flip = files.add(roles, "flip", stem + ".flip.png");
    return maps;
}

}  // namespace oitref
