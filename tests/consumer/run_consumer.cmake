# ctest driver: cmake --install the predictor component of BINARY_DIR into WORK_DIR/prefix, then configure,
# build and run the consumer project in SOURCE_DIR against it.
include(${CMAKE_CURRENT_LIST_DIR}/../install_step.cmake)
require_defined(BINARY_DIR SOURCE_DIR WORK_DIR GENERATOR CXX)
install_component(crowdsight_predictor)
if(NOT EXISTS ${WORK_DIR}/prefix/include/crowdsight/predictor/predictor.hpp)
  message(FATAL_ERROR "install tree lacks the public headers")
endif()
file(GLOB_RECURSE cfg ${WORK_DIR}/prefix/*/crowdsightConfigVersion.cmake)
if(NOT cfg)
  message(FATAL_ERROR "install tree lacks crowdsightConfigVersion.cmake")
endif()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
    "-DCMAKE_CXX_FLAGS=${EXTRA_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${EXTRA_FLAGS}")
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/consumer)
