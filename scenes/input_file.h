// Files that other people made, read under one rule (docs/security.md). A file named on the
// command line may lie anywhere: the user chose it. A file named inside another file (a scene's
// mesh, a glTF buffer or image, a results document's images, a sweep manifest's scenes) must
// lie, its symbolic links resolved, inside the naming file's folder or inside a folder the user
// allows (--allow-path). Every file read is a regular file (a folder, FIFO, socket or device is
// refused at once, without blocking on it) no larger than the memory the run may use, and its
// identity (device and inode) is recorded, so that no output of the run replaces it, whatever
// path names it (checkNotAnInput).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace oitref {

// Allows files named inside other files to lie under `folder` as well (its symbolic links
// resolved). Throws SceneError when it is not a folder. For the whole process: the command line
// calls it before any file is read.
void allowInputRoot(const std::filesystem::path& folder);

// The folders allowInputRoot added, resolved, in the order given (for a sweep's jobs).
std::vector<std::filesystem::path> allowedInputRoots();

// A file opened for reading. The constructor throws SceneError naming the file when it is
// missing, is not a regular file, or is larger than the memory available.
class InputFile {
public:
    // `what` names the file's role in messages: "scene file", "mesh file", "image", ...
    InputFile(const std::filesystem::path& file, std::string_view what);
    ~InputFile();
    InputFile(const InputFile&) = delete;
    InputFile& operator=(const InputFile&) = delete;

    const std::filesystem::path& path() const { return path_; }
    std::uint64_t size() const { return size_; }
    // The whole file; throws SceneError when it cannot be read to its end.
    std::string read() const;

private:
    std::filesystem::path path_;
    std::string what_;
    int fd_ = -1;
    std::uint64_t size_ = 0;
};

// InputFile(file, what).read().
std::string readInputFile(const std::filesystem::path& file, std::string_view what);

// The file that `name`, as written inside `referencing` ("meshes/bunny.ply", a glTF buffer's
// uri), names: resolved against the folder of `referencing`, then its symbolic links. Throws
// SceneError "WHERE: the WHAT 'NAME' lies outside ..." when it lies outside that folder and
// outside every allowed root, whether it exists or not, so that a refusal tells nothing of
// other folders. `where` places the name in messages ("s.json: objects[0].mesh.file"); the
// referencing file by default.
std::filesystem::path resolveReference(const std::filesystem::path& referencing,
                                       std::string_view name, std::string_view what,
                                       std::string_view where = {});

// The same rule for a path a library has already joined (Assimp's buffers and material
// files): `file`, resolved, must lie inside `folder` or an allowed root. Returns it resolved.
std::filesystem::path containedPath(const std::filesystem::path& file,
                                    const std::filesystem::path& folder,
                                    std::string_view referencing, std::string_view what);

// Whether `a` and `b` both exist and are the same file (device and inode), whatever their
// spelling: for the checks a command makes of its outputs against its inputs before any work.
bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b);

// Throws SceneError when `output` exists and is a file this run has read (the same device and
// inode: a hard link, a symbolic link or another spelling of the same path count too). `what`
// names the output in the message ("--out", "--diff").
void checkNotAnInput(const std::filesystem::path& output, std::string_view what);

}  // namespace oitref
