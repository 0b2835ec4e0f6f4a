# phri_camera: the stereo camera model, its calibration files and rectification, the neck's
# kinematics (OpenCV core + calib3d; used by perception and by the simulator's renderer).
# phri_perception: colour segmentation, stereo matching, triangulation, tracking, calibration
# (pure of DDS). phri-perception: the process (DDS adapter).
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d imgcodecs videoio)

add_library(phri_camera STATIC src/camera.cpp src/neck.cpp)
target_include_directories(phri_camera PUBLIC include)
target_include_directories(phri_camera SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(phri_camera PUBLIC opencv_core opencv_calib3d Eigen3::Eigen phri_core_config)
phri_target_warnings(phri_camera)

add_library(phri_perception STATIC src/params.cpp src/color_segmentation.cpp src/stereo_pipeline.cpp src/tracker.cpp src/stereo_calibration.cpp src/image_source.cpp src/obstacle_output.cpp)
target_include_directories(phri_perception PUBLIC include)
target_link_libraries(phri_perception PUBLIC phri_camera opencv_imgproc opencv_imgcodecs opencv_videoio)
phri_target_warnings(phri_perception)


add_executable(phri-perception src/main.cpp)
target_link_libraries(phri-perception PRIVATE phri_perception phri_sim_camera phri_kinematics phri_core)
phri_target_warnings(phri-perception)

add_subdirectory(tests)
