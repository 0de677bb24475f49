// Reading an untrusted HDF5 file in a child process.  HDF5 1.10 can crash
// (a memcpy beyond its global heap in H5HG_read) or loop forever (a damaged
// variable-length string) on some damaged files; fuzzing found both
// (docs/hard-cases.md, "Fuzzing").  Neither can be caught in-process, so a
// command that reads such a file runs the read in a child: a child killed by
// a signal, or still reading after the time limit, is reported as a damaged
// file naming `file`, exit status 2, and this process goes on unharmed.
// What the child writes to standard output is passed on by this process once
// the child has ended: the time limit counts the reading, not a slow reader
// of the output (a pager, `| head`); a crashed child's output is dropped; and
// a failed write (a full disk) is an error, exit status 2.
#pragma once

#include <functional>
#include <string>

namespace veridem {

// Runs `body` in a child process (here, if no pipe or child can be made) under an
// alarm of `time_limit_s` seconds and returns its exit status: the body's own
// return value, or 2 after a crash, when the time ran out (the message then
// ends with `limit_hint`, e.g. which option sets the limit) or when its output
// could not be written.
int run_contained(const std::string& file, unsigned time_limit_s, const std::string& limit_hint, const std::function<int()>& body);

}  // namespace veridem
