"""Command line: python3 -m model_gen {generate,import-urdf} ...

Exit status: 0 success, 2 invalid input (the message names file, line and field).
"""

import argparse
import sys

from . import __version__
from .errors import ModelError


def _generate(args):
    from . import emit, model

    # Every file is read, checked and rendered before any header is written: a bad file leaves
    # the output directory as it was.
    by_name = {}
    for path in args.model:
        m = model.load(path)
        if args.expect_name is not None and m.name != args.expect_name:
            raise ModelError(path, None, "name", f"'{m.name}', but this build expects '{args.expect_name}' "
                             f"(the file's name): its header would replace {m.name}.hpp")
        if m.name in by_name:
            raise ModelError(path, None, "name", f"'{m.name}' is also the name of {by_name[m.name].path}: both would write {m.name}.hpp")
        by_name[m.name] = m
    rendered = [(m, emit.render(m)) for m in by_name.values()]
    for m, text in rendered:
        out = emit.write_text(m, text, args.output)
        if args.verbose:
            print(out)
    return 0


def _import_urdf(args):
    from . import urdf

    urdf.import_chain(args.urdf, args.root, args.tip, args.output, name=args.name)
    return 0


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m model_gen", description=__doc__)
    parser.add_argument("--version", action="version", version=f"cfik model_gen {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    gen = sub.add_parser("generate", help="validate model files and write one C++ header per model")
    gen.add_argument("model", nargs="+", help="model file(s) (YAML)")
    gen.add_argument("-o", "--output", required=True, help="output directory; writes DIR/<name>.hpp")
    gen.add_argument("--expect-name", metavar="NAME",
                     help="refuse a model whose name is not NAME (the build passes the file's stem)")
    gen.add_argument("-v", "--verbose", action="store_true")
    gen.set_defaults(func=_generate)
    imp = sub.add_parser("import-urdf", help="write a model file (convention: chain) from a URDF chain")
    imp.add_argument("urdf")
    imp.add_argument("--root", required=True, help="root link (becomes the base frame B)")
    imp.add_argument("--tip", required=True, help="tip link (becomes the end-effector E)")
    imp.add_argument("--name", help="model name (default: the URDF robot name)")
    imp.add_argument("-o", "--output", required=True, help="output model file (YAML)")
    imp.set_defaults(func=_import_urdf)
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except ModelError as exc:
        print(f"model_gen: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
