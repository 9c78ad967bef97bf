"Resource/UI/HudLayout.res"
{
	"HudHealth" [$WIN32]
	{
		"fieldName" "HudHealth"
		"xpos" "16" [!$X360]
		"xpos" "32" [$X360]
		"ypos" "r64" [$WIN32 && !$OSX]
		"visible" "1" [$LINUX || $POSIX]
	}
	unquoted_key unquoted_value
	"empty" ""
}
