# The PCI interface unit (rtl/pci, top rbcvr_pci_unit) and the board's PCI
# device (rtl/board/rbcvr_pci_device.v) verilated into rbcvr_rtl (the
# plain-C++ PCI bus-functional models and monitor they run with are the
# sim/pci layer). Included by sim/rtl/CMakeLists.txt.
# RBCVR_RTL_PCI_DIR verilates another copy of the unit instead (a planted
# fault, to see which tests catch it; docs/rtl_pci.md).
set(RBCVR_RTL_PCI_DIR ${PROJECT_SOURCE_DIR}/rtl/pci CACHE PATH "Verilog sources of rbcvr_pci_unit")
file(GLOB RBCVR_RTL_PCI_SOURCES CONFIGURE_DEPENDS ${RBCVR_RTL_PCI_DIR}/*.v)
rbcvr_verilate(PREFIX Vrbcvr_pci_unit TOP rbcvr_pci_unit TRACE
  SOURCES ${RBCVR_RTL_PCI_SOURCES}
  INCLUDE_DIRS ${RBCVR_RTL_PCI_DIR})

# The board's PCI device: the same unit (RegInputs = 1) inside its pins.
rbcvr_verilate(PREFIX Vrbcvr_pci_device TOP rbcvr_pci_device TRACE
  SOURCES ${RBCVR_RTL_PCI_SOURCES} ${PROJECT_SOURCE_DIR}/rtl/board/rbcvr_pci_device.v
  INCLUDE_DIRS ${RBCVR_RTL_PCI_DIR} ${PROJECT_SOURCE_DIR}/rtl/board)

