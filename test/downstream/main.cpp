// Compiled against the installed headers by the 'downstream_install' test.
#include <CGAL/Global_conformal_parameterization/Error_code.h>

#ifdef GCP_HAS_CHOLMOD
extern "C" {
#include <cholmod.h>
}
#endif

#include <cstdio>

int main()
{
  namespace GCP = CGAL::Global_conformal_parameterization;
#ifdef GCP_HAS_CHOLMOD
  cholmod_common common;
  cholmod_start(&common);
  cholmod_finish(&common);
  std::printf("CHOLMOD linked\n");
#endif
  std::printf("Global_conformal_parameterization found: OK means \"%s\"\n",
              GCP::get_error_message(GCP::OK));
  return 0;
}
