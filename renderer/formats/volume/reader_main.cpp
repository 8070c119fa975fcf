// tfs-reader: the isolated reader process (formats/volume/isolated.h). Not for users: the app
// runs it with a pipe as its standard output.
#include "renderer/formats/volume/isolated.h"

int main(int argc, char** argv) { return tfs::detail::readerHelperMain(argc, argv); }
