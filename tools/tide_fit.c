/* Reproduces the tide-calibration fit figures of docs/environment.md.
 * Build: cc -std=c11 -O2 -Icore/include tools/tide_fit.c build/builtin/libfairway.a -lm -o /tmp/tide_fit */
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include "fairway/tide.h"
#include "fairway/climate.h"
#include "fairway/gencheck.h"
#include "../fixtures/campha/campha_tables.h"
int main(void){
  fw_tide_targets g={2.30,4.22,0.38}; fw_tide_residual r={0.0223,0.0132,0.0};
  fw_tide t; fw_tide_calib_info info; fw_error e={0};
  fw_tide_calibrate_k1o1(&g,1.0,&r,&t,&info,&e);
  printf("z0 %.17g\nA %.17g\nlong-run mean %.5f p1 %.6f p99 %.6f iters %d\n",t.z0_m,t.c[0].amplitude_m,info.mean_m,info.p1_m,info.p99_m,info.iterations);
  double pmax; fw_tide_exceedance_prob(&t, 4.0, &pmax, NULL); printf("P(z>4.0)=%.5f\n",pmax);
  size_t n=360*96; double *z=malloc(19*365*96*sizeof*z); fw_rng rng;
  double sm=0,s1=0,s9=0,smn=0,smx=0,qm=0,q1=0,q9=0, mn=1e9,mx=-1e9; int R=50;
  for(int k=0;k<R;k++){fw_rng_init(&rng,2008,k); /* random start phase in the beat cycle */
    fw_tide_series(&t,&rng,24.0*k*37.1,0.25,n,z,NULL); fw_level_stats st; fw_level_stats_compute(z,n,&st,NULL);
    sm+=st.mean_m; s1+=st.p1_m; s9+=st.p99_m; qm+=st.mean_m*st.mean_m; q1+=st.p1_m*st.p1_m; q9+=st.p99_m*st.p99_m; smn+=st.min_m; smx+=st.max_m; if(st.min_m<mn)mn=st.min_m; if(st.max_m>mx)mx=st.max_m;}
  printf("360d x %d: mean %.4f±%.4f p1 %.4f±%.4f p99 %.4f±%.4f min avg %.3f (lowest %.3f) max avg %.3f (highest %.3f)\n",R,sm/R,sqrt(qm/R-sm*sm/R/R),s1/R,sqrt(q1/R-s1*s1/R/R),s9/R,sqrt(q9/R-s9*s9/R/R),smn/R,mn,smx/R,mx);
  size_t n19=19*365*96; fw_rng_init(&rng,2008,0); fw_tide_series(&t,&rng,0,0.25,n19,z,NULL); fw_level_stats st; fw_level_stats_compute(z,n19,&st,NULL);
  printf("19 yr: mean %.4f p1 %.4f p99 %.4f min %.4f max %.4f sd %.4f\n",st.mean_m,st.p1_m,st.p99_m,st.min_m,st.max_m,st.sd_m);
  double ratios[]={0.0,0.5,0.8,1.0,1.25};
  for(int k=0;k<5;k++){fw_tide tt; fw_tide_calibrate_k1o1(&g,ratios[k],&r,&tt,&info,NULL); printf("ratio %.2f: A_K1 %.4f A_O1 %.4f  max astro %.3f\n",ratios[k],tt.c[0].amplitude_m,tt.c[1].amplitude_m,tt.z0_m+tt.c[0].amplitude_m+tt.c[1].amplitude_m);}
  /* waves */
  double ang[8]; fw_climate_spec s=campha_spec(ang);
  for(int f=0;f<2;f++){ s.gamma_fit=f; fw_climate_info ci; fw_climate *c = fw_climate_new(&s,&ci,&e);
    double q[8]; fw_climate_gamma_class_probs(c,q,NULL); const double *p=fw_climate_p_hs(c);
    double cnt[8]; for(int i=0;i<8;i++) cnt[i]=p[i]*8760.0; /* one year of hourly states */
    fw_gof gg; fw_gof_chisq(cnt,q,8,2,5,&gg,NULL);
    printf("fit %d: shape %.4f scale %.4f mean %.4f; chi2 vs table as 8760 hourly counts %.1f dof %g p %.3g; class%%:",f,ci.gamma_shape,ci.gamma_scale,ci.gamma_shape*ci.gamma_scale,gg.stat,gg.dof,gg.p_value);
    for (int i = 0; i < 8; i++) printf(" %.2f", 100 * q[i]);
    printf("\n");
    if(f==1){ enum{N=20000}; fw_seastate *ss=malloc(N*sizeof*ss); fw_rng_init(&rng,20080601,0);
      for(int i=0;i<N;i++) fw_climate_sample(c,FW_CLIMATE_TABLE,&rng,&ss[i],NULL);
      const char*nm[]={"HsxTz","Hs","Tz","dir"}; for(int k=0;k<4;k++){fw_climate_check(c,k,ss,N,&gg,NULL); printf("table sampling %s: chi2 %.2f dof %g p %.3f cells %zu pooled %zu\n",nm[k],gg.stat,gg.dof,gg.p_value,gg.cells,gg.pooled);}
      free(ss);}
    fw_climate_free(c);}
  free(z); return 0;}
