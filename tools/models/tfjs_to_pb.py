#!/usr/bin/python3
"""Convert a TF.js graph model (model.json + weight shards) to a frozen TensorFlow GraphDef (.pb)
that OpenCV 4.6's dnn importer (cv::dnn::readNetFromTensorflow) accepts.

Uses only numpy (Debian's python3-numpy; run it with /usr/bin/python3). The protobuf wire format
is written by hand (varints, length-delimited fields, fixed32 floats), following the field numbers
of tensorflow/core/framework/{graph,node_def,attr_value,tensor,tensor_shape,types}.proto.

Rewrites applied so that OpenCV 4.6 imports the graph (each works around an importer fault):
  * fused ops are split: _FusedConv2D / FusedDepthwiseConv2dNative / _FusedMatMul become the plain
    op, an AddV2 with the bias (BiasAdd after a bias-less depthwise conv crashes the importer),
    and the fused activation as its own node;
  * int32 constants are written both as tensor_content and as int_val (ConcatV2 reads int_val);
  * Mul / Add / AddV2 with a constant first operand get it moved second (the importer only treats
    the second operand as the constant scale / shift);
  * AddN with two inputs becomes AddV2; nodes whose inputs are all constants are folded;
  * a Pad with several consumers is duplicated, one copy per consumer;
  * the graph is cut at --outputs (e.g. CenterNet before TopKV2) and unreachable nodes dropped.

Usage: tfjs_to_pb.py MODEL_JSON OUT_PB [--outputs NAME[,NAME...]] [--force]
Skips the work (and says so) when OUT_PB is newer than the model, its shards and this script.
"""

import argparse
import base64
import json
import os
import struct
import sys

import numpy as np

# tensorflow/core/framework/types.proto
DTYPES = {
    "DT_FLOAT": 1, "DT_DOUBLE": 2, "DT_INT32": 3, "DT_UINT8": 4, "DT_INT16": 5, "DT_INT8": 6,
    "DT_STRING": 7, "DT_INT64": 9, "DT_BOOL": 10, "DT_UINT16": 17, "DT_HALF": 19,
}
NP_OF = {"DT_FLOAT": np.float32, "DT_INT32": np.int32, "DT_BOOL": np.bool_, "DT_INT64": np.int64,
         "DT_UINT8": np.uint8}
JS_DTYPE = {"float32": "DT_FLOAT", "int32": "DT_INT32", "bool": "DT_BOOL"}


class ConversionError(Exception):
    pass


# ---------------------------------------------------------------- protobuf wire format encoder
def varint(n):
    if n < 0:
        n += 1 << 64  # int64 two's complement
    out = bytearray()
    while True:
        b = n & 0x7F
        n >>= 7
        if n:
            out.append(b | 0x80)
        else:
            out.append(b)
            return bytes(out)


def key(field, wire):
    return varint((field << 3) | wire)


def f_varint(field, n):
    return key(field, 0) + varint(int(n))


def f_bytes(field, data):
    if isinstance(data, str):
        data = data.encode()
    return key(field, 2) + varint(len(data)) + data


def f_float(field, x):
    return key(field, 5) + struct.pack("<f", float(x))


def packed_varints(field, values):
    return f_bytes(field, b"".join(varint(int(v)) for v in values))


def packed_floats(field, values):
    return f_bytes(field, struct.pack("<%df" % len(values), *values))


# ------------------------------------------------------------------------------- messages
def tensor_shape(dims, unknown_rank=False):
    """TensorShapeProto: dim = 2 (Dim: size = 1), unknown_rank = 3."""
    if unknown_rank:
        return f_varint(3, 1)
    return b"".join(f_bytes(2, f_varint(1, d)) for d in dims)


def shape_from_json(js):
    if js.get("unknownRank"):
        return tensor_shape([], True)
    return tensor_shape([int(d.get("size", 0)) for d in js.get("dim", [])])


def tensor_proto(dtype_name, array):
    """TensorProto: dtype = 1, tensor_shape = 2, tensor_content = 4, float_val = 5, int_val = 7."""
    if dtype_name not in DTYPES:
        raise ConversionError("unsupported constant dtype %s" % dtype_name)
    array = np.ascontiguousarray(array, dtype=NP_OF[dtype_name])
    out = f_varint(1, DTYPES[dtype_name]) + f_bytes(2, tensor_shape(array.shape))
    if array.size:
        out += f_bytes(4, array.astype(array.dtype.newbyteorder("<")).tobytes())
    if dtype_name == "DT_INT32" and array.size:
        out += packed_varints(7, array.ravel().tolist())  # the importer reads int_val for some ops
    return out


def attr_value(js):
    """AttrValue from its protobuf-JSON form: list = 1, s = 2, i = 3, f = 4, b = 5, type = 6,
    shape = 7, tensor = 8."""
    if "list" in js:
        lst = js["list"]
        out = b""
        for s in lst.get("s", []):
            out += f_bytes(2, base64.b64decode(s))
        if lst.get("i"):
            out += packed_varints(3, [int(i) for i in lst["i"]])
        if lst.get("f"):
            out += packed_floats(4, [float(f) for f in lst["f"]])
        if lst.get("b"):
            out += packed_varints(5, [1 if b else 0 for b in lst["b"]])
        if lst.get("type"):
            out += packed_varints(6, [DTYPES[t] for t in lst["type"]])
        for sh in lst.get("shape", []):
            out += f_bytes(7, shape_from_json(sh))
        return f_bytes(1, out)
    if "s" in js:
        return f_bytes(2, base64.b64decode(js["s"]))
    if "i" in js:
        return f_varint(3, int(js["i"]))
    if "f" in js:
        return f_float(4, float(js["f"]))
    if "b" in js:
        return f_varint(5, 1 if js["b"] else 0)
    if "type" in js:
        return f_varint(6, DTYPES[js["type"]])
    if "shape" in js:
        return f_bytes(7, shape_from_json(js["shape"]))
    raise ConversionError("unsupported attribute value %r" % (js,))


def node_def(node):
    """NodeDef: name = 1, op = 2, input = 3, attr = 5 (map entries: key = 1, value = 2)."""
    out = f_bytes(1, node["name"]) + f_bytes(2, node["op"])
    for i in node.get("input", []):
        out += f_bytes(3, i)
    for k in sorted(node.get("attr", {})):
        out += f_bytes(5, f_bytes(1, k) + f_bytes(2, node["attr"][k]))  # attr already encoded
    return out


def graph_def(nodes):
    """GraphDef: node = 1, versions = 4 (VersionDef: producer = 1)."""
    return b"".join(f_bytes(1, node_def(n)) for n in nodes) + f_bytes(4, f_varint(1, 1))


# ------------------------------------------------------------------------------- reading
def read_weights(model, folder):
    values = {}
    for group in model["weightsManifest"]:
        blob = b""
        for p in group["paths"]:
            path = os.path.join(folder, p)
            if not os.path.exists(path):
                raise ConversionError("weight shard %s is missing" % path)
            with open(path, "rb") as f:
                blob += f.read()
        off = 0
        for w in group["weights"]:
            shape = [int(s) for s in w["shape"]]
            n = int(np.prod(shape)) if shape else 1
            q = w.get("quantization")
            if q:
                qdt = {"float16": np.float16, "uint8": np.uint8, "uint16": np.uint16}[q["dtype"]]
                raw = np.frombuffer(blob, qdt, n, off)
                off += n * np.dtype(qdt).itemsize
                if q["dtype"] == "float16":
                    a = raw.astype(np.float32)
                else:
                    a = raw.astype(np.float32) * q["scale"] + q["min"]
            else:
                dt = {"float32": np.float32, "int32": np.int32, "bool": np.bool_}[w["dtype"]]
                a = np.frombuffer(blob, dt, n, off)
                off += n * np.dtype(dt).itemsize
            if off > len(blob):
                raise ConversionError("weight shards are truncated (need %d bytes, have %d)"
                                      % (off, len(blob)))
            values[w["name"]] = (JS_DTYPE[w["dtype"]], a.reshape(shape))
        if off != len(blob):
            raise ConversionError("weight shards hold %d bytes, the manifest describes %d"
                                  % (len(blob), off))
    return values


def base(name):
    return name.lstrip("^").split(":")[0]


# ------------------------------------------------------------------------------- rewriting
FUSABLE_ACTIVATIONS = {"Relu", "Relu6", "Elu", "Sigmoid", "Tanh"}
PLAIN_OF = {"_FusedConv2D": "Conv2D", "FusedDepthwiseConv2dNative": "DepthwiseConv2dNative",
            "_FusedMatMul": "MatMul"}
FUSED_ONLY_ATTRS = {"fused_ops", "num_args", "epsilon", "leakyrelu_alpha"}


def split_fused(node):
    ops = [base64.b64decode(s).decode() for s in node["attr"]["fused_ops"]["list"].get("s", [])]
    if not ops or ops[0] != "BiasAdd" or len(ops) > 2 or (len(ops) == 2 and
                                                         ops[1] not in FUSABLE_ACTIVATIONS):
        raise ConversionError("node %s: fused ops %s are not supported" % (node["name"], ops))
    name = node["name"]
    x, w, b = node["input"][:3]
    attrs = {k: v for k, v in node["attr"].items() if k not in FUSED_ONLY_ATTRS}
    plain = {"name": name + "/plain", "op": PLAIN_OF[node["op"]], "input": [x, w], "attr": attrs}
    tattr = {"T": node["attr"]["T"]} if "T" in node["attr"] else {}
    bias = {"name": name if len(ops) == 1 else name + "/bias", "op": "AddV2",
            "input": [plain["name"], b], "attr": dict(tattr)}
    out = [plain, bias]
    if len(ops) == 2:
        out.append({"name": name, "op": ops[1], "input": [bias["name"]], "attr": dict(tattr)})
    return out


FOLDABLE = {
    "Identity": lambda a: a[0], "Mul": lambda a: a[0] * a[1], "Add": lambda a: a[0] + a[1],
    "AddV2": lambda a: a[0] + a[1], "Sub": lambda a: a[0] - a[1], "RealDiv": lambda a: a[0] / a[1],
    "Neg": lambda a: -a[0], "Sqrt": lambda a: np.sqrt(a[0]), "Rsqrt": lambda a: 1 / np.sqrt(a[0]),
    "Reshape": lambda a: a[0].reshape(a[1]), "Square": lambda a: a[0] * a[0],
}


def rewrite(nodes, consts, outputs):
    # 1. split fused ops
    flat = []
    for n in nodes:
        if n["op"] in PLAIN_OF:
            flat.extend(split_fused(n))
        else:
            flat.append(n)
    # 2. fold nodes whose inputs are all constants (in topological order: repeat to a fixpoint)
    changed = True
    while changed:
        changed = False
        for n in flat:
            if n["op"] in FOLDABLE and n.get("input") and all(base(i) in consts and ":" not in i
                                                              for i in n["input"]):
                args = [consts[base(i)][1] for i in n["input"]]
                dtype = consts[base(n["input"][0])][0]
                consts[n["name"]] = (dtype, np.asarray(FOLDABLE[n["op"]](args)))
                n["op"], n["input"], n["attr"] = "Const", [], {"dtype": {"type": dtype}}
                changed = True
    # 3. operand order, AddN
    for n in flat:
        if n["op"] in ("Mul", "Add", "AddV2") and len(n["input"]) == 2:
            a, b = n["input"]
            if base(a) in consts and base(b) not in consts:
                n["input"] = [b, a]
        if n["op"] == "AddN" and len(n["input"]) == 2:
            n["op"] = "AddV2"
            n["attr"] = {"T": n["attr"]["T"]} if "T" in n["attr"] else {}
    # 4. cut at the outputs: keep what they depend on
    by_name = {n["name"]: n for n in flat}
    for o in outputs:
        if o not in by_name:
            raise ConversionError("output node %s is not in the graph" % o)
    keep, stack = set(), list(outputs)
    while stack:
        name = stack.pop()
        if name in keep:
            continue
        keep.add(name)
        if name not in by_name:
            raise ConversionError("node %s is used but not defined" % name)
        stack.extend(base(i) for i in by_name[name].get("input", []))
    flat = [n for n in flat if n["name"] in keep]
    # 5. duplicate Pad nodes with several consumers
    consumers = {}
    for n in flat:
        for k, i in enumerate(n.get("input", [])):
            consumers.setdefault(base(i), []).append((n, k))
    extra = []
    for n in flat:
        if n["op"] in ("Pad", "PadV2", "MirrorPad") and len(consumers.get(n["name"], [])) > 1:
            for j, (c, k) in enumerate(consumers[n["name"]][1:], start=1):
                dup = dict(n, name="%s/dup%d" % (n["name"], j), input=list(n["input"]))
                extra.append((n["name"], dup))
                c["input"][k] = dup["name"]
    for orig, dup in extra:
        flat.insert(flat.index(by_name[orig]) + 1, dup)
    return flat


def encode_nodes(nodes, consts):
    out = []
    for n in nodes:
        attr = {}
        for k, v in n.get("attr", {}).items():
            if k.startswith("_") or k == "value":
                continue  # grappler hints; the constant's value is written below
            attr[k] = attr_value(v)
        if n["op"] == "Const":
            if n["name"] not in consts:
                raise ConversionError("constant %s has no weights in the manifest" % n["name"])
            dtype, array = consts[n["name"]]
            attr["dtype"] = attr_value({"type": dtype})
            attr["value"] = f_bytes(8, tensor_proto(dtype, array))
        out.append({"name": n["name"], "op": n["op"], "input": n.get("input", []), "attr": attr})
    return out


def convert(model_json, out_pb, outputs):
    folder = os.path.dirname(os.path.abspath(model_json))
    try:
        with open(model_json) as f:
            model = json.load(f)
    except (OSError, ValueError) as e:
        raise ConversionError("cannot read %s: %s" % (model_json, e))
    if model.get("format") != "graph-model" or "modelTopology" not in model:
        raise ConversionError("%s is not a TF.js graph model" % model_json)
    consts = read_weights(model, folder)
    nodes = [dict(n, input=list(n.get("input", [])), attr=dict(n.get("attr", {})))
             for n in model["modelTopology"]["node"]]
    if not outputs:
        outputs = [base(o["name"]) for o in model.get("signature", {}).get("outputs", {}).values()]
    nodes = rewrite(nodes, consts, outputs)
    data = graph_def(encode_nodes(nodes, consts))
    tmp = out_pb + ".tmp"
    with open(tmp, "wb") as f:
        f.write(data)
    os.replace(tmp, out_pb)  # never leave a half-written .pb behind
    return len(nodes), len(data)


def up_to_date(model_json, out_pb):
    if not os.path.exists(out_pb):
        return False
    inputs = [model_json, os.path.abspath(__file__)]
    try:
        with open(model_json) as f:
            model = json.load(f)
        folder = os.path.dirname(os.path.abspath(model_json))
        inputs += [os.path.join(folder, p) for g in model["weightsManifest"] for p in g["paths"]]
    except (OSError, ValueError, KeyError):
        return False
    t = os.path.getmtime(out_pb)
    return all(os.path.exists(p) and os.path.getmtime(p) <= t for p in inputs)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("model_json")
    ap.add_argument("out_pb")
    ap.add_argument("--outputs", default="", help="comma-separated node names to cut the graph at")
    ap.add_argument("--force", action="store_true", help="convert even when up to date")
    args = ap.parse_args()
    outputs = [o for o in args.outputs.split(",") if o]
    if not args.force and up_to_date(args.model_json, args.out_pb):
        print("tfjs_to_pb: %s is up to date" % args.out_pb)
        return 0
    try:
        n, size = convert(args.model_json, args.out_pb, outputs)
    except ConversionError as e:
        print("tfjs_to_pb: error: %s" % e, file=sys.stderr)
        return 1
    print("tfjs_to_pb: wrote %s (%d nodes, %d bytes)" % (args.out_pb, n, size))
    return 0


if __name__ == "__main__":
    sys.exit(main())
