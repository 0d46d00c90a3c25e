from imm_ident.cli import main

main()
