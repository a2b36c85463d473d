// What the binary was built from.
#pragma once

namespace replan {

// The source commit this binary was built from ("<sha>-dirty" with uncommitted changes to
// tracked files; "unknown" when built outside a git checkout).
const char* BuildCommit();

}  // namespace replan
