import { Command, CommanderError } from 'commander';
import { registerBench } from './commands/bench.js';
import { compileCommand } from './commands/compile.js';
import { evalCommand } from './commands/eval.js';
import { kindsCommand } from './commands/kinds.js';
import { registerMesh } from './commands/mesh.js';
import { registerRender } from './commands/render.js';
import { validateCommand } from './commands/validate.js';
import { UserError } from './io.js';

/**
 * Runs the CLI with `argv` (without node and script); resolves to the exit code. Never throws for
 * user errors. Every module imported here is light (graph, compiler, commander): render and bench
 * load the browser side, three.js's renderer and the presets only when they run.
 */
export async function main(argv: string[]): Promise<number> {
  let code = 0;
  const program = new Command()
    .name('sdfgraph')
    .description('Validate, compile, evaluate, render and mesh sdfgraph scene files.')
    .exitOverride()
    .configureOutput({ writeErr: (s) => process.stderr.write(s) });
  program
    .command('validate')
    .argument('<file>', 'scene file (.sdfgraph.json)')
    .description('check a scene file; print every problem')
    .action((file: string) => {
      code = validateCommand(file);
    });
  program
    .command('compile')
    .argument('<file>', 'scene file')
    .option('-t, --target <target>', 'webgl2 | webgl1 | snippet | shadertoy', 'webgl2')
    .option('--bake', 'inline param values as constants instead of uniforms')
    .option('-o, --output <file>', 'write to a file instead of stdout')
    .description('compile a scene to GLSL')
    .action((file: string, opts) => {
      code = compileCommand(file, opts);
    });
  program
    .command('eval')
    .argument('<file>', 'scene file')
    .argument('<points...>', 'points as X,Y,Z')
    .option('--time <seconds>', 'animation time', '0')
    .description('print the distance at each point, one per line')
    .action((file: string, points: string[], opts) => {
      code = evalCommand(file, points, opts);
    });
  program
    .command('kinds')
    .option('--json', 'print the catalog as JSON')
    .description('list the node kinds')
    .action((opts) => {
      code = kindsCommand(opts);
    });
  registerRender(program, (c) => (code = c));
  registerMesh(program, (c) => (code = c));
  registerBench(program, (c) => (code = c));
  try {
    await program.parseAsync(pointsAsOperands(argv), { from: 'user' });
    return code;
  } catch (e) {
    if (e instanceof CommanderError) return e.exitCode === 0 ? 0 : 1;
    if (e instanceof UserError) {
      process.stderr.write(`sdfgraph: ${e.message}\n`);
      return 1;
    }
    process.stderr.write(`sdfgraph: internal error: ${(e as Error).stack ?? e}\n`);
    return 70;
  }
}

/** `eval` points such as -1.5,2,0 look like flags to a parser; pass them as operands after `--`. */
function pointsAsOperands(argv: string[]): string[] {
  if (argv[0] !== 'eval' || argv.includes('--')) return argv;
  const isPoint = (a: string) => /^-?[\d.][^,]*,[^,]*,/.test(a);
  return [...argv.filter((a) => !isPoint(a)), '--', ...argv.filter(isPoint)];
}
