// Force-included after smpicxx's smpi_helpers.h into radiosity_src/command_line.cpp only: that header
// defines exit(x) as a macro, which breaks CLI11's member function App::exit(error, out, err)
// and the call app.exit(e). The command line is parsed before the solver starts; an exit on a
// bad option may end the whole simulation, which is what a bad option should do.
#undef exit
