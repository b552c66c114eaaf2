cdpm_add_mpi_transport()
