fitgrasp_add_test(png_file_test DEPS fitgrasp_image PNG::PNG)
