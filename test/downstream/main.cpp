// Compiled against the installed headers by the 'downstream_install' test.
#include <CGAL/Global_conformal_parameterization/Error_code.h>

#ifdef CGAL_GCP_HAS_CHOLMOD
extern "C" {
#include <cholmod.h>
}
#endif

#include <cstdio>
#include <cstring>

int main()
{
  namespace GCP = CGAL::Global_conformal_parameterization;
#ifdef CGAL_GCP_HAS_CHOLMOD
  cholmod_common common;
  cholmod_start(&common);
  cholmod_finish(&common);
  std::printf("CHOLMOD linked\n");
#endif
  std::printf("Global_conformal_parameterization %s found: OK means \"%s\"\n",
              CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_VERSION_STR, GCP::get_error_message(GCP::Error_code::OK));
  // The CMake package's version is the header's.
  if(std::strcmp(PACKAGE_VERSION, CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_VERSION_STR) != 0)
  {
    std::printf("version mismatch: package %s, header %s\n", PACKAGE_VERSION,
                CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_VERSION_STR);
    return 1;
  }
  return 0;
}
