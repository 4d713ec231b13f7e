// The checks that keep a sweep's folder the sweep's own before a shard or the merge writes into
// it: nothing in it that a write would follow out of it, and no results of another manifest.
#pragma once

namespace oitref {

struct SweepCommandOptions;  // sweep_command.h
struct SweepManifest;        // sweep_manifest.h

// A sweep's folder may come from others (copied back from a cluster, unpacked from an archive)
// and the sweep writes into it: throws InputError for a symbolic link in it, which a write would
// follow out of the folder, or anything but files and folders.
void checkSweepFolder(const SweepCommandOptions& options);

// Records the manifest `options.out` belongs to (its first shard does, in manifest.json), or
// checks that the folder's is `manifest`: throws InputError for another manifest's folder, or
// for a folder holding files of its own that is not a sweep's yet.
void claimFolder(const SweepManifest& manifest, const SweepCommandOptions& options);

}  // namespace oitref
