riprap_add_test(test_dem dem SOURCES test_chung_ooi_normal.cpp LIBS riprap_dem)
