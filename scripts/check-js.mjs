// Parses every JavaScript module named on the command line, as `node --check`
// does, in one process (`make lint`; a node per file took ten seconds). A
// file that does not parse is handed to `node --check`, whose message names
// the line and column.
//   node --experimental-vm-modules scripts/check-js.mjs FILE ...
import { spawnSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import vm from 'node:vm';

let bad = 0;
for (const file of process.argv.slice(2)) {
  try {
    new vm.SourceTextModule(readFileSync(file, 'utf8'), { identifier: file });
  } catch {
    spawnSync(process.execPath, ['--check', file], { stdio: 'inherit' });
    bad++;
  }
}
process.exit(bad ? 1 : 0);
