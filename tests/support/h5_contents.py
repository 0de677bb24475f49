"""Every dataset's bytes and every attribute of an HDF5 file, by path: two
files are bit-identical in content when their contents() are equal.
Imported by the end-to-end tests (tests/hard, tests/cli) that compare a
resumed run with an uninterrupted one."""
import h5py


def contents(path):
    out = {}
    with h5py.File(path, "r") as f:
        for k, v in f.attrs.items():
            out["/@" + k] = repr(v)

        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                value = obj[()]
                out[name] = value if isinstance(value, bytes) else value.tobytes()
            for k, v in obj.attrs.items():
                out[name + "@" + k] = repr(v)

        f.visititems(visit)
    return out
