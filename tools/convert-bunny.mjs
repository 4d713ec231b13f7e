#!/usr/bin/env node
// Converts the npm package `bunny` (the Stanford bunny as positions + cells, by Mikola Lysenko)
// into scenes/meshes/bunny.ply once, so that the build needs neither node nor the network.
// The coordinates are written unchanged (y up, about 10 units tall); scenes scale it.
//
//   mkdir /tmp/bunny && cd /tmp/bunny && npm install bunny
//   node tools/convert-bunny.mjs /tmp/bunny/node_modules/bunny scenes/meshes/bunny.ply
import { createRequire } from 'node:module';
import { writeFileSync } from 'node:fs';
import { resolve } from 'node:path';

const [packageDir, outFile] = process.argv.slice(2);
if (!packageDir || !outFile) {
    console.error('usage: convert-bunny.mjs PATH/TO/node_modules/bunny OUT.ply');
    process.exit(2);
}
const { positions, cells } = createRequire(import.meta.url)(resolve(packageDir));

// oitref's front faces wind counter-clockwise seen from outside. The package's cells do (1.0.1);
// the signed volume checks that, so that a changed package cannot silently turn the bunny
// inside out (back-face culling would then show its inside).
let volume = 0;
for (const [a, b, c] of cells) {
    const [p, q, r] = [positions[a], positions[b], positions[c]];
    volume += p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0]) +
              p[2] * (q[0] * r[1] - q[1] * r[0]);
}
if (volume <= 0) {
    console.error(`cells wind clockwise (signed volume ${volume}); expected counter-clockwise`);
    process.exit(1);
}

const lines = [
    'ply',
    'format ascii 1.0',
    'comment Stanford bunny (Stanford 3D Scanning Repository), via npm package bunny 1.0.1',
    'comment converted by tools/convert-bunny.mjs; see scenes/meshes/CREDITS.md',
    `element vertex ${positions.length}`,
    'property float x',
    'property float y',
    'property float z',
    `element face ${cells.length}`,
    'property list uchar int vertex_indices',
    'end_header',
];
for (const p of positions) lines.push(p.join(' '));
for (const [a, b, c] of cells) lines.push(`3 ${a} ${b} ${c}`);
writeFileSync(outFile, lines.join('\n') + '\n');
console.log(`${outFile}: ${positions.length} vertices, ${cells.length} triangles`);
