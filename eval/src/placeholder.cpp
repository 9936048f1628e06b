// eval lands with issue 3.
