// Reading a file through Assimp with oitref's checks (assimp_file.h).
#include "assimp_file.h"

#include "gltf_file.h"
#include "input_file.h"
#include "mesh_header.h"
#include "scene.h"

#include <assimp/BaseImporter.h>
#include <assimp/DefaultIOSystem.h>
#include <assimp/DefaultLogger.hpp>
#include <assimp/Importer.hpp>
#include <assimp/LogStream.hpp>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <mutex>
#include <new>
#include <optional>
#include <sstream>
#include <string_view>

namespace oitref {

namespace {

// Assimp reports some repairs only as log warnings: glTF faces with out-of-range indices are
// "dropped" (IndexOutOfRange.gltf imports with one triangle fewer and no error). A scene that
// silently misses triangles is bad input, so those warnings are collected and become errors.
// The logger is process-wide: it is installed only while no one else has one, and imports are
// serialised while it is.
class DroppedDataLog : public Assimp::LogStream {
public:
    DroppedDataLog() : owner_(Assimp::DefaultLogger::isNullLogger()) {
        if (!owner_) return;
        Assimp::DefaultLogger::create(nullptr, Assimp::Logger::NORMAL, 0);
        Assimp::DefaultLogger::get()->attachStream(this, Assimp::Logger::Warn);
    }
    ~DroppedDataLog() override {
        if (owner_) {
            Assimp::DefaultLogger::get()->detachStream(this, Assimp::Logger::Warn);
            Assimp::DefaultLogger::kill();
        }
    }
    DroppedDataLog(const DroppedDataLog&) = delete;
    DroppedDataLog& operator=(const DroppedDataLog&) = delete;

    void write(const char* message) override {
        if (std::string_view(message).find("dropped") != std::string_view::npos)
            dropped_ += message;
    }
    const std::string& dropped() const { return dropped_; }

private:
    bool owner_;
    std::string dropped_;
};

std::mutex importMutex;

// The files Assimp opens, under input_file.h's rule: the file itself from the bytes read
// already, any other (a glTF buffer, an OBJ's material library) only inside the file's folder or
// an allowed root, read whole through InputFile. A refusal is kept and reported after the
// import, whether Assimp gave up on it or went on without the file.
class ContainedIOSystem : public Assimp::DefaultIOSystem {
public:
    ContainedIOSystem(std::filesystem::path file, std::string name, std::string bytes,
                      FileNames names)
        : file_(std::move(file)), name_(std::move(name)), bytes_(std::move(bytes)), names_(names) {}

    bool Exists(const char* path) const override { return open(path, false).has_value(); }

    Assimp::IOStream* Open(const char* path, const char* mode) override {
        if (std::strchr(mode, 'w') || std::strchr(mode, 'a')) return nullptr;
        std::optional<std::string> bytes = open(path, true);
        if (!bytes) return nullptr;
        auto* buffer = new std::uint8_t[std::max<std::size_t>(bytes->size(), 1)];
        std::memcpy(buffer, bytes->data(), bytes->size());
        return new Assimp::MemoryIOStream(buffer, bytes->size(), true);
    }

    void Close(Assimp::IOStream* stream) override { delete stream; }

    const std::string& refused() const { return refused_; }

private:
    // The bytes of `path` (none unless `read`), or nothing, its refusal recorded, when the rule
    // refuses it.
    std::optional<std::string> open(const char* path, bool read) const {
        try {
            std::filesystem::path p(path);
            std::error_code ec;
            if (std::filesystem::equivalent(p, file_, ec)) return read ? bytes_ : std::string();
            // Assimp joins the file's folder and the URI as written: the URI part is decoded.
            const std::string folder = file_.parent_path().string() + "/";
            if (names_ == FileNames::Uris && p.string().rfind(folder, 0) == 0)
                if (const auto decoded = percentDecoded(p.string().substr(folder.size())))
                    p = folder + *decoded;
            const InputFile in(containedPath(p, file_.parent_path(), name_, "file"), "file");
            return read ? in.read() : std::string();
        } catch (const SceneError& e) {
            if (refused_.empty()) refused_ = e.what();
            return std::nullopt;
        }
    }

    std::filesystem::path file_;
    std::string name_;
    std::string bytes_;
    FileNames names_;
    mutable std::string refused_;
};

// Refuses a file whose positions or normals are not finite, naming the first one.
void checkFinite(const aiScene& scene, const std::string& name) {
    for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
        const aiMesh& mesh = *scene.mMeshes[m];
        for (const auto& [values, what] :
             {std::pair{mesh.mVertices, "position"}, std::pair{mesh.mNormals, "normal"}}) {
            if (!values) continue;
            for (unsigned v = 0; v < mesh.mNumVertices; ++v)
                if (!std::isfinite(values[v].x) || !std::isfinite(values[v].y) ||
                    !std::isfinite(values[v].z))
                    throw SceneError(name + ": mesh " + std::to_string(m) + ": " + what + " " +
                                     std::to_string(v) + " is not finite (NaN or infinity)");
        }
    }
}

// Assimp's message on one line, or what to say when it gives none.
std::string reason(const char* message) {
    std::string text = message ? message : "";
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    for (std::size_t at; (at = text.find('\n')) != std::string::npos;) text.replace(at, 1, "; ");
    return text.empty() ? "(Assimp gives no reason)" : text;
}

// MeshFormats::Checked, by extension: the formats whose structure oitref checks before Assimp
// does (OFF, PLY and binary STL headers in mesh_header.h, glTF 2.0 in gltf_file.h) or that have
// none to check (OBJ, ASCII STL).
constexpr std::string_view kFormats[] = {"obj", "ply", "stl", "off", "gltf", "glb"};

bool readsExtension(std::string_view extension) {
    return std::find(std::begin(kFormats), std::end(kFormats), extension) != std::end(kFormats);
}

std::string formatList() {
    std::string list;
    for (const std::string_view f : kFormats) list += (list.empty() ? "." : ", .") + std::string(f);
    return list;
}

// Leaves `importer` only the importers of kFormats.
void keepOnlyReadFormats(Assimp::Importer& importer) {
    for (std::size_t i = importer.GetImporterCount(); i-- > 0;) {
        std::istringstream extensions(importer.GetImporterInfo(i)->mFileExtensions);
        bool keep = false;
        for (std::string e; extensions >> e;) keep = keep || readsExtension(e);
        if (keep) continue;
        Assimp::BaseImporter* unused = importer.GetImporter(i);
        importer.UnregisterLoader(unused);
        delete unused;  // UnregisterLoader leaves it to the caller
    }
}

}  // namespace

struct AssimpFile::Impl {
    std::unique_lock<std::mutex> lock{importMutex};
    std::optional<DroppedDataLog> log{std::in_place};
    Assimp::Importer importer;
};

AssimpFile::AssimpFile(const std::filesystem::path& file, std::string bytes,
                       unsigned postProcessing, FileNames names, MeshFormats formats)
    : name_(file.string()) {
    std::string extension = file.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (formats == MeshFormats::Checked &&
        (extension.empty() || !readsExtension(std::string_view(extension).substr(1))))
        throw SceneError(name_ + ": not a mesh file oitref reads from others (by its extension: " +
                         formatList() + "; convert it to glTF 2.0)");
    checkMeshHeader(bytes, file, name_);
    impl_ = std::make_unique<Impl>();
    if (formats == MeshFormats::Checked) keepOnlyReadFormats(impl_->importer);
    // The importer owns its IO system.
    auto* io =
        new ContainedIOSystem(std::filesystem::absolute(file), name_, std::move(bytes), names);
    impl_->importer.SetIOHandler(io);
    // Read as the file has it, check its numbers, then post-process. The check comes first
    // because aiProcess_JoinIdenticalVertices merges a NaN vertex into another one (NaN
    // compares equal to nothing, so it matches by accident), which would turn it into a
    // degenerate triangle instead of an error. aiProcess_FindInvalidData is left out on
    // purpose: it would silently repair NaN/infinite data that we report.
    Assimp::Importer& importer = impl_->importer;
    const aiScene* scene = importer.ReadFile(std::filesystem::absolute(file).string(),
                                             aiProcess_ValidateDataStructure);
    if (!io->refused().empty()) throw SceneError(io->refused());
    if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode) {
        // Assimp turns running out of memory into an error string; it is not bad input.
        if (std::strstr(importer.GetErrorString(), "bad_alloc")) throw std::bad_alloc();
        throw SceneError(name_ +
                         ": Assimp cannot import the file: " + reason(importer.GetErrorString()));
    }
    checkFinite(*scene, name_);
    scene = importer.ApplyPostProcessing(postProcessing);
    if (!scene)
        throw SceneError(name_ +
                         ": Assimp cannot import the file: " + reason(importer.GetErrorString()));
    if (!impl_->log->dropped().empty()) {
        throw SceneError(
            name_ + ": Assimp dropped part of the file: " + reason(impl_->log->dropped().c_str()));
    }
    // The logger goes while the lock is still held; the scene stays with the importer.
    impl_->log.reset();
    scene_ = scene;
}

AssimpFile::~AssimpFile() = default;

}  // namespace oitref
