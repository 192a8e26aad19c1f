// Runs the Khronos glTF-Validator (npm package `gltf-validator`) on .gltf / .glb files.
//
//   node validate_gltf.mjs [--validator DIR] [--strict | --expect-errors] FILE...
//
// DIR is where `npm install --prefix DIR gltf-validator` put it (DIR/node_modules/gltf-validator);
// it may also be that node_modules folder or the package folder itself. Without --validator, the
// environment variable GIMBAL_GLTF_VALIDATOR_DIR is used, then Node's own module resolution.
//
// Prints the issue counts and every message for each file. Exit status:
//   0   no file has an error or a warning (--strict: nor an info or a hint; --expect-errors, for
//       negative tests: every file has at least one error),
//   1   otherwise,
//   2   bad usage or an unreadable file,
//   77  the validator is not installed (the tests' SKIP_RETURN_CODE).
import { readFileSync, existsSync } from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';

const kSkip = 77;
const kSeverity = ['error', 'warning', 'info', 'hint'];

function usage(message) {
  console.error(`validate_gltf: ${message}`);
  console.error('usage: node validate_gltf.mjs [--validator DIR] [--strict | --expect-errors] ' +
                'FILE...');
  process.exit(2);
}

function parseArgs(argv) {
  const args = { dir: process.env.GIMBAL_GLTF_VALIDATOR_DIR || '', mode: 'normal', files: [] };
  for (let i = 0; i < argv.length; ++i) {
    if (argv[i] === '--validator') {
      if (i + 1 >= argv.length) usage('--validator needs a directory');
      args.dir = argv[++i];
    } else if (argv[i] === '--strict' || argv[i] === '--expect-errors') {
      args.mode = argv[i].slice(2);
    } else if (argv[i].startsWith('--')) {
      usage(`unknown option ${argv[i]}`);
    } else {
      args.files.push(argv[i]);
    }
  }
  if (args.files.length === 0) usage('no file given');
  return args;
}

// Loads gltf-validator from DIR (any of the three layouts above) or, without DIR, from Node's path.
function loadValidator(dir) {
  const candidates = dir
    ? [path.join(dir, 'node_modules', 'gltf-validator'), path.join(dir, 'gltf-validator'), dir]
    : ['gltf-validator'];
  const require = createRequire(import.meta.url);
  for (const candidate of candidates) {
    if (dir && !existsSync(path.join(candidate, 'package.json'))) continue;
    try {
      return require(dir ? path.resolve(candidate) : candidate);
    } catch (error) {
      if (dir) throw error;  // present but broken: a real failure, not a skip
    }
  }
  const where = dir ? `in ${dir}` : 'on the Node module path';
  console.log(`SKIPPED: gltf-validator not found ${where}; ` +
              `install it with: npm install --prefix <dir> gltf-validator`);
  process.exit(kSkip);
}

async function validateFile(validator, file, mode) {
  let bytes;
  try {
    bytes = new Uint8Array(readFileSync(file));
  } catch (error) {
    console.error(`validate_gltf: cannot read ${file}: ${error.message}`);
    return 2;
  }
  // External buffers and images of a .gltf are resolved next to the file.
  const externalResourceFunction = (uri) =>
      Promise.resolve(new Uint8Array(readFileSync(path.resolve(path.dirname(file),
                                                               decodeURIComponent(uri)))));
  let report;
  try {
    report = await validator.validateBytes(bytes, {
      uri: path.basename(file),
      maxIssues: 0,  // 0: report every issue
      externalResourceFunction,
    });
  } catch (error) {
    console.error(`validate_gltf: ${file}: the validator could not run: ${error}`);
    return 1;
  }
  const issues = report.issues;
  console.log(`${file}: validator ${report.validatorVersion}: ${issues.numErrors} errors, ` +
              `${issues.numWarnings} warnings, ${issues.numInfos} infos, ${issues.numHints} hints`);
  for (const m of issues.messages) {
    const where = m.pointer !== undefined ? ` at ${m.pointer}`
                : m.offset !== undefined  ? ` at byte ${m.offset}`
                                          : '';
    console.log(`  ${kSeverity[m.severity] ?? m.severity} ${m.code}${where}: ${m.message}`);
  }
  if (mode === 'expect-errors') {
    if (issues.numErrors > 0) return 0;
    console.log(`${file}: expected at least one error`);
    return 1;
  }
  let failed = issues.numErrors > 0 || issues.numWarnings > 0;
  if (mode === 'strict') failed = failed || issues.numInfos > 0 || issues.numHints > 0;
  return failed ? 1 : 0;
}

const args = parseArgs(process.argv.slice(2));
const validator = loadValidator(args.dir);
let status = 0;
for (const file of args.files) {
  status = Math.max(status, await validateFile(validator, file, args.mode));
}
process.exit(status);
