#!/usr/bin/python3
"""Validate diagram YAML files against the arfds diagram schema (schemas/diagram.schema.json).

usage: /usr/bin/python3 tools/schema/validate.py SCHEMA FILE.yaml...

Prints `file:line:column: at PATH: message` for each problem and exits 1 if any file is
invalid, 0 if all are valid, 2 on a usage or read error. YAML is read as YAML 1.2 reads it
(as yaml-cpp and editors' language servers do): `on`/`off`/`yes`/`no` are text, `1e30` a
number. Needs Debian's python3-yaml and python3-jsonschema.
"""
import difflib
import json
import re
import sys

import jsonschema
import yaml


class Yaml12Loader(yaml.SafeLoader):
    pass


# YAML 1.1's booleans (yes/no/on/off) are text in YAML 1.2; only true/false are booleans.
Yaml12Loader.yaml_implicit_resolvers = {
    k: [(tag, rx) for tag, rx in v if tag != 'tag:yaml.org,2002:bool']
    for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
Yaml12Loader.add_implicit_resolver(
    'tag:yaml.org,2002:bool', re.compile(r'^(?:true|True|TRUE|false|False|FALSE)$'), list('tTfF'))
# YAML 1.2 floats: 1e30, -1e-5 (YAML 1.1 wants a dot).
Yaml12Loader.add_implicit_resolver(
    'tag:yaml.org,2002:float',
    re.compile(r'^[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)?$|^[-+]?\.(?:inf|Inf|INF)$|^\.(?:nan|NaN|NAN)$'),
    list('-+0123456789.'))


def node_at(node, path):
    """The YAML node at a JSON path (the deepest one that exists)."""
    for key in path:
        if isinstance(node, yaml.MappingNode):
            nxt = None
            for k, v in node.value:
                if k.value == str(key):
                    nxt = v
                    break
            if nxt is None:
                return node
            node = nxt
        elif isinstance(node, yaml.SequenceNode) and isinstance(key, int) and key < len(node.value):
            node = node.value[key]
        else:
            return node
    return node


def suggestion(error):
    """' (did you mean 'k'?)' for a misspelt key, from the names the schema allows there."""
    if error.validator != 'additionalProperties' or not isinstance(error.instance, dict):
        return ''
    allowed = list(error.schema.get('properties', {}))
    hints = []
    for key in error.instance:
        if key not in allowed:
            near = difflib.get_close_matches(str(key), allowed, n=1, cutoff=0.6)
            if not near:
                near = [a for a in allowed if a.lower() == str(key).lower()]
            if near:
                hints.append("'%s' for '%s'" % (near[0], key))
    return ' (did you mean %s?)' % ', '.join(hints) if hints else ''


def path_text(path):
    out = ''
    for p in path:
        out += '[%d]' % p if isinstance(p, int) else ('.' if out else '') + str(p)
    return out or '(top level)'


def main(argv):
    if len(argv) < 3:
        sys.stderr.write(__doc__)
        return 2
    try:
        with open(argv[1]) as f:
            schema = json.load(f)
    except (OSError, ValueError) as e:
        sys.stderr.write('%s: cannot read the schema: %s\n' % (argv[1], e))
        return 2
    validator = jsonschema.Draft7Validator(schema)
    bad = False
    for file in argv[2:]:
        try:
            with open(file) as f:
                text = f.read()
            doc = yaml.load(text, Loader=Yaml12Loader)
            tree = yaml.compose(text, Loader=Yaml12Loader)
        except (OSError, yaml.YAMLError) as e:
            sys.stderr.write('%s: cannot read: %s\n' % (file, e))
            return 2
        errors = sorted(validator.iter_errors(doc), key=lambda e: list(map(str, e.absolute_path)))
        for e in errors:
            bad = True
            n = node_at(tree, e.absolute_path)
            mark = n.start_mark if n is not None else None
            where = '%s:%d:%d' % (file, mark.line + 1, mark.column + 1) if mark else file
            print('%s: at %s: %s%s' % (where, path_text(e.absolute_path), e.message, suggestion(e)))
    return 1 if bad else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
