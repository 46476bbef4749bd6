hgv_add_test(plant_atmosphere_test LABEL unit SOURCES atmosphere_test.cc LIBS hgv_plant)
hgv_add_test(plant_aerodynamics_test LABEL unit SOURCES aerodynamics_test.cc LIBS hgv_plant)
hgv_add_test(plant_rk4_test LABEL unit SOURCES rk4_test.cc sin_cos_test.cc model_rk4_step_test.cc
             LIBS hgv_plant)
hgv_add_test(plant_model_test LABEL unit SOURCES hgv_model_test.cc LIBS hgv_plant)
hgv_add_test(plant_measurement_test LABEL unit SOURCES measurement_test.cc LIBS hgv_plant)
hgv_add_test(plant_ziggurat_normal_test LABEL unit SOURCES ziggurat_normal_test.cc LIBS hgv_plant)
